"""What the lockstep's rostests share (test_participant_*.py): a launch of their own started and stopped
around each run, a recorder of raw message bytes, and waits with a bound."""
import os
import signal
import subprocess
import threading
import time

import rospy
from rosgraph_msgs.msg import Clock, Log


def wait_for(predicate, timeout, step=0.02):
    """Polls predicate until it holds or timeout (wall s) passes; returns its last value."""
    deadline = time.monotonic() + timeout
    while True:
        value = predicate()
        if value or time.monotonic() > deadline:
            return value
        time.sleep(step)


def runs_of(messages):
    """A topic's recorded messages (Recorder.messages[topic]) split into runs: a run starts where the stamp goes
    back (a reset)."""
    runs = [[]]
    for m in messages:
        if runs[-1] and m[1] < runs[-1][-1][1]:
            runs.append([])
        runs[-1].append(m)
    return runs


def unnumbered(run, until):
    """The bytes of a run's messages stamped up to until (s), with header.seq zeroed."""
    return [b"\0\0\0\0" + m[2][4:] for m in run if m[1] <= round(until * 1e9)]


class Launch:
    """roslaunch ARGS in a session of its own against this test's master; stopped (the whole session) on exit."""

    def __init__(self, args, log):
        self.args = ["roslaunch"] + list(args)
        self.log = log
        self.proc = None

    def __enter__(self):
        with open(self.log, "w") as out:
            self.proc = subprocess.Popen(self.args, stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
        return self

    def __exit__(self, *exc):
        try:
            os.killpg(self.proc.pid, signal.SIGINT)
            self.proc.wait(20)
        except subprocess.TimeoutExpired:
            os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait(5)
        except ProcessLookupError:
            pass
        # Nodes that outlived roslaunch (in its session): none may reach the next run.
        try:
            os.killpg(self.proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        return False

    def output(self):
        with open(self.log, errors="replace") as f:
            return f.read()


class Recorder:
    """Raw bytes of every message on the given topics: {topic: [(seq, stamp_ns, bytes)]} (header-first
    messages), and the latest /clock and every /rosout line."""

    def __init__(self, topics):
        self.lock = threading.Lock()
        self.messages = {t: [] for t in topics}
        self.clock = 0.0
        self.logs = []
        self.subs = [rospy.Subscriber(t, rospy.AnyMsg, self._cb, callback_args=t, queue_size=None, tcp_nodelay=True)
                     for t in topics]
        self.subs.append(rospy.Subscriber("/clock", Clock, self._clock, queue_size=1))
        # /rosout itself: rostest runs no rosout node, so nothing publishes /rosout_agg.
        self.subs.append(rospy.Subscriber("/rosout", Log, self._log, queue_size=None))

    def _cb(self, msg, topic):
        b = msg._buff
        seq = int.from_bytes(b[0:4], "little")
        stamp = int.from_bytes(b[4:8], "little") * 10**9 + int.from_bytes(b[8:12], "little")
        with self.lock:
            self.messages[topic].append((seq, stamp, bytes(b)))

    def _clock(self, msg):
        self.clock = msg.clock.to_sec()

    def _log(self, msg):
        with self.lock:
            self.logs.append((msg.level, msg.name, msg.msg))

    def connected(self):
        return all(s.get_num_connections() > 0 for s in self.subs[:-2])

    def count(self, topic):
        with self.lock:
            return len(self.messages[topic])

    def latest(self, topic):
        with self.lock:
            m = self.messages[topic]
            return m[-1][1] * 1e-9 if m else 0.0

    def upto(self, topic, until):
        """The messages stamped at or before until (s)."""
        with self.lock:
            return [m for m in self.messages[topic] if m[1] <= round(until * 1e9)]

    def close(self):
        for s in self.subs:
            s.unregister()


def start_clock(timeout=30.0):
    """Calls /sim_clock/start (the launches hold time at start until the test is subscribed)."""
    from std_srvs.srv import Empty
    rospy.wait_for_service("/sim_clock/start", timeout)
    rospy.ServiceProxy("/sim_clock/start", Empty)()
