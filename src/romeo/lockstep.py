"""The client helper of romeo's lockstep for a rospy node: exact participation (docs/fleets.md, "Guidance in
the loop"). The C++ helper, include/romeo/ros/participation/participant.h, does the same.

    from romeo.lockstep import Participant
    p = Participant(period=0.05, lag=0.05)
    p.subscribe('/romeo1/scan', LaserScan, scan_cb)      # instead of rospy.Subscriber
    p.subscribe('/romeo1/odom', Odometry, odom_cb)
    cmd = p.publisher('/romeo1/cmd', DriveCommand)       # instead of rospy.Publisher
    p.on_step(step)                                      # step(t): answer time t (publish through cmd)
    p.join()                                             # blocks until the clock has it; raises LockstepError
    rospy.spin()

For every time t = k * period the simulation's clock says, once everything it was handed up to t is done,
the last header.seq it has published on each input. The helper hands the node exactly those messages (each to
its callback, ordered by stamp, then by the order of subscribe(), whatever order they arrived in), then calls
step(t), then tells the clock that t is answered and how many messages it has published on each output. The
clock passes t + lag only once all of them have reached it, and a command stamped t (the helper stamps what
step(t) publishes with t) drives the vehicle from t + lag on. So the node's inputs, its commands and every
stream of the simulation are the same in every run, whatever the node's compute time. Callbacks and step()
run on one thread of the helper's, one at a time. A gap in an input's header.seq (a message lost on the way)
is an ERROR: the node then waits for ever, and the clock names it. The node must not read the time from
rospy.Time.now() (it depends on when /clock arrived) but from t. After a reset of the simulation
(sim_clock/reset) the helper drops what it holds of the old run and calls the node's on_reset(t0) first.
"""
import collections
import queue
import threading
import time

import rospy

from romeo.msg import LockstepAnswer, LockstepInputs
from romeo.srv import JoinLockstep, JoinLockstepResponse


class LockstepError(RuntimeError):
    """The clock refused the participant, or did not take it within the timeout."""


def stamp_of(t):
    """rospy.Time of t (s), to the nanosecond as roscpp's ros::Time(t) has it (from_sec truncates)."""
    return rospy.Time(0, int(round(t * 1e9)))


class InputGate:
    """What the helper does with an exact participant's inputs, without ROS: holds each message until an
    announcement covers it, then hands over every message up to the announced header.seq of each input,
    ordered by stamp, then by input, then by seq (never by arrival), and then asks for the answer to that
    time. deliver(i, msg), step(t): called in that order; lost(i, seq, last): a gap in an input's seq. A lost
    message is never handed over: no time whose announcement covers it is answered (the clock then holds and
    names the participant)."""

    def __init__(self, inputs, deliver, step, lost=None):
        self._deliver, self._step, self._lost = deliver, step, lost
        self._buffers = [collections.deque() for _ in range(inputs)]  # (seq, stamp_ns, msg), not handed out
        self._received = [-1] * inputs  # the last seq received, -1: none
        self._first_lost = [-1] * inputs  # the first seq that never arrived, -1: none
        self._pending = collections.deque()  # announcements (t, seqs) not answered yet
        self._floor = [-1] * inputs  # a reset's: messages up to this seq are the old run's, dropped
        self.gaps = 0

    def take(self, i, seq, stamp_ns, msg):
        if seq <= self._floor[i]:
            return  # the old run's, arriving after the reset
        last = self._received[i]
        if last >= 0 and seq != last + 1:
            self.gaps += seq - last - 1
            if self._first_lost[i] < 0:
                self._first_lost[i] = last + 1
            if self._lost:
                self._lost(i, seq, last)
        self._received[i] = seq
        self._buffers[i].append((seq, stamp_ns, msg))
        self._complete()

    def restart(self, seqs):
        """The run starts over (the clock's reset): every message up to seqs (each input's last of the old run)
        is dropped, those held and those still on their way, and nothing announced before is answered."""
        self._pending.clear()
        for i, s in enumerate(seqs):
            self._floor[i] = max(self._floor[i], s)
            buf = self._buffers[i]
            while buf and buf[0][0] <= s:
                buf.popleft()
            if 0 <= self._first_lost[i] <= s:
                self._first_lost[i] = -1
            self._received[i] = max(self._received[i], s)

    def announce(self, t, seqs):
        self._pending.append((t, list(seqs)))
        self._complete()

    def _complete(self):
        while self._pending:
            t, seqs = self._pending[0]
            if any(s >= 0 and (self._received[i] < s or 0 <= self._first_lost[i] <= s) for i, s in enumerate(seqs)):
                return  # not everything announced is in yet (or never will be)
            self._pending.popleft()
            items = []
            for i, s in enumerate(seqs):
                buf = self._buffers[i]
                while buf and buf[0][0] <= s:
                    seq, stamp, msg = buf.popleft()
                    items.append((stamp, i, seq, msg))
            items.sort(key=lambda x: x[:3])
            for _, i, _, msg in items:
                self._deliver(i, msg)
            self._step(t)


class Output:
    """A publisher of a participant: stamps what the node publishes in step(t) with t, and counts it."""

    def __init__(self, participant, topic, data_class, queue_size):
        self._participant = participant
        self._pub = rospy.Publisher(topic, data_class, queue_size=queue_size, tcp_nodelay=True)
        self.topic = self._pub.resolved_name
        self.count = 0

    def publish(self, msg):
        t = self._participant.time
        if t is not None and hasattr(msg, "header"):
            msg.header.stamp = stamp_of(t)
        self._pub.publish(msg)
        self.count += 1

    def connected_to(self, node):
        return self._pub.impl.has_connection(node)


class Participant:
    """An exact participant of the lockstep: this node (rospy.get_name()) answers every period (s); the clock
    may run lag (s) ahead of its last answer. Both multiples of the clock's step, lag at least one step."""

    def __init__(self, period, lag):
        self.period = float(period)
        self.lag = float(lag)
        self.name = rospy.get_name()
        self.time = None  # the time being answered (s), during step()
        self._inputs = []     # [topic, callback, subscriber]
        self._outputs = []
        self._step = None
        self._reset = None
        self._events = queue.Queue()
        self._gate = None
        self._thread = None
        self._answer_pub = None

    @property
    def gaps(self):
        """Input messages lost on the way (gaps in header.seq)."""
        return self._gate.gaps if self._gate else 0

    def subscribe(self, topic, data_class, callback):
        """An input: a topic of the simulation, with numbered header.seq; callback(msg) on the helper's thread."""
        i = len(self._inputs)
        sub = rospy.Subscriber(topic, data_class, lambda m: self._events.put(("msg", i, m)), queue_size=None,
                               tcp_nodelay=True)
        self._inputs.append([sub.resolved_name, callback, sub])
        return sub

    def publisher(self, topic, data_class, queue_size=100):
        out = Output(self, topic, data_class, queue_size)
        self._outputs.append(out)
        return out

    def on_step(self, callback):
        self._step = callback

    def on_reset(self, callback):
        """callback(t0): the simulation was reset (sim_clock/reset) and starts over at t0 (s): the node forgets
        what it knew of the old run. Called on the helper's thread, before any message of the new run."""
        self._reset = callback

    def _ready(self, manager):
        """This side's links are up: the manager subscribes to the answers and outputs, the inputs and the
        announcements have a publisher (the clock checks its side of those)."""
        if not manager or not self._answer_pub.impl.has_connection(manager):
            return False
        if self._announce_sub.get_num_connections() == 0:
            return False
        if any(s.get_num_connections() == 0 for _, _, s in self._inputs):
            return False
        return all(o.connected_to(manager) for o in self._outputs)

    def join(self, timeout=60.0):
        """Joins the lockstep (before simulated time starts, for runs that replay: list the node in the clock's
        `participants`). Returns the simulated time (s) it joined at."""
        self._answer_pub = rospy.Publisher(self.name + "/lockstep/answer", LockstepAnswer, queue_size=1000,
                                           tcp_nodelay=True)
        self._announce_sub = rospy.Subscriber(self.name + "/lockstep/inputs", LockstepInputs,
                                              lambda m: self._events.put(("inputs", m)), queue_size=None,
                                              tcp_nodelay=True)
        self._gate = InputGate(len(self._inputs), lambda i, m: self._inputs[i][1](m), self._answer, self._lost)
        self._thread = threading.Thread(target=self._run, name="lockstep", daemon=True)
        self._thread.start()
        deadline = time.monotonic() + timeout
        rospy.wait_for_service("/lockstep/join", timeout)
        join = rospy.ServiceProxy("/lockstep/join", JoinLockstep)
        manager, why = "", "no answer"
        while time.monotonic() < deadline and not rospy.is_shutdown():
            r = join(participant=self.name, inputs=[t for t, _, _ in self._inputs],
                     outputs=[o.topic for o in self._outputs], period=self.period, lag=self.lag,
                     ready=self._ready(manager))
            manager, why = r.manager, r.message
            if r.status == JoinLockstepResponse.JOINED:
                return r.time
            if r.status == JoinLockstepResponse.REFUSED:
                raise LockstepError("the lockstep refused %s: %s" % (self.name, r.message))
            time.sleep(0.02)
        raise LockstepError("%s did not join the lockstep within %g s: %s" % (self.name, timeout, why))

    def _run(self):
        while not rospy.is_shutdown():
            try:
                event = self._events.get(timeout=0.5)
            except queue.Empty:
                continue
            if event[0] == "msg":
                m = event[2]
                self._gate.take(event[1], m.header.seq, m.header.stamp.to_nsec(), m)
            elif event[1].restart:
                self._gate.restart(event[1].seqs)
                if self._reset:
                    self._reset(event[1].t)
            else:
                self._gate.announce(event[1].t, event[1].seqs)

    def _lost(self, i, seq, last):
        rospy.logerr("[%s] lockstep input %s: header.seq %d after %d, %d message(s) lost on the way (a publisher "
                     "queue too short for the lag?)", self.name, self._inputs[i][0], seq, last, seq - last - 1)

    def _answer(self, t):
        self.time = t
        if self._step:
            self._step(t)
        try:
            self._answer_pub.publish(LockstepAnswer(t=t, counts=[o.count for o in self._outputs]))
        except rospy.ROSException:
            if not rospy.is_shutdown():
                raise
