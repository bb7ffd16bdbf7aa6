"""What the runner records of a seed, without ROS: the messages of the vehicle under test as plain values,
sorted into the seed they belong to, and when the seed ends (the goal reached, a collision when that ends
a seed, or the time limit). Called from the subscribers' threads; the runner waits on `ended`.

A reset restarts simulated time (header.seq counts on), so a message of the seed before may still arrive
after the next seed has begun. Each topic has one publisher, and a link delivers in order, with stamps
and seq increasing: on each topic, the seed's messages are those from the first one whose stamp or seq is
not above the message before it (time went back to the start) on, or from a later one whose stamp is not
above the one before (the launch's own start, then the reset's). A topic without a message before the seed
takes its first message as the seed's; collisions are sparse and taken as they come. The runner begins a
seed before it asks for the reset, so whatever the reset publishes counts for the new seed; and before a
reset it holds the clock and waits until ground_truth, clearance and dcx have arrived up to the last control
period before the hold (ros_io), so for those nothing of the time before is on its way. ground_truth comes
in batches (ros_io, ground_truth_batch): a batch's header.seq goes with its first sample, the others have
none."""
import math
import threading

from romeo.scenario.criteria import in_goal
from romeo.scenario.track import Track


class Recorder:
    """begin(seed), start(t0) once the reset said its start time, feed it, finish() -> Track. Stamps in: s of
    simulated time; seq: header.seq (None: not numbered)."""

    def __init__(self, scenario, stop_at_collision, stop_at_goal=True):
        """stop_at_goal False: the goal does not end a seed (it runs to its time limit, or a collision that ends
        it); reach_goal still takes the first time base_link is inside."""
        self._scenario, self._stop_at_collision, self._stop_at_goal = scenario, stop_at_collision, stop_at_goal
        self._lock = threading.Lock()
        self._arrived = threading.Condition(self._lock)  # notified by every message (wait_last)
        self._track, self._start = None, None
        self.ended = threading.Event()
        self.last = {}  # per topic, (stamp, seq) of the newest message received, of whichever seed
        self._in_seed = set()  # the topics whose messages belong to the seed now
        self._rows = {}  # per topic, the seed's rows with absolute stamps
        self.newest = None  # the newest ground_truth stamp of the seed (s), None before the first
        self._end_stamp, self._end_reason = None, None

    def begin(self, seed, fresh=False):
        """fresh: nothing before counts (the first seed, when time never ran before it: what the simulation
        published at its start time then is superseded by the reset)."""
        with self._lock:
            if fresh:
                self.last = {}
            self._track, self._start, self.newest = Track(seed), None, None
            self._in_seed, self._rows = set(), {}
            self._end_stamp = self._end_reason = None
            self.ended.clear()

    def start(self, t0):
        """The seed's start time (s): its t = 0, and the time limit counts from it."""
        with self._lock:
            self._start = t0

    def _take(self, topic, stamp, seq, gated=True):
        """True if a message on `topic` belongs to the seed (and before its end)."""
        prev = self.last.get(topic)
        self.last[topic] = (stamp, seq)
        self._arrived.notify_all()
        if self._track is None:
            return False
        if gated and topic not in self._in_seed:
            went_back = prev is None or stamp <= prev[0] or (seq is not None and prev[1] is not None and seq <= prev[1])
            if not went_back:
                return False  # the seed before's, still on its way
            self._in_seed.add(topic)
        elif gated and prev is not None and stamp <= prev[0]:
            # Time went back again: what came before was the launch's own start, superseded by the reset (the
            # first seed of a launch); the seed's messages start here, as after any other reset.
            self._rows.pop(topic, None)
        return self._end_stamp is None or stamp <= self._end_stamp + 1e-9

    def wait_last(self, topics, due, timeout):
        """Waits up to timeout s of wall time until the newest message of each of topics ("gt", "clearance",
        "dcx", ...) is stamped at or after due (s); returns whether they are."""
        with self._arrived:
            return self._arrived.wait_for(lambda: all(self.last.get(k, (-1.0,))[0] >= due for k in topics), timeout)

    def _end(self, stamp, reason):
        if self._end_stamp is None:
            self._end_stamp, self._end_reason = stamp, reason
            self.ended.set()

    def ground_truth(self, stamp, x, y, yaw, speed, yaw_rate, seq=None):
        with self._lock:
            if not self._take("gt", stamp, seq):
                return
            self.newest = stamp
            self._rows.setdefault("gt", []).append((stamp, x, y, yaw, speed, yaw_rate))
            goal = self._scenario.goal
            if self._stop_at_goal and goal is not None and in_goal(goal, x, y):
                self._end(stamp, "goal")
            elif self._start is not None and stamp - self._start >= self._scenario.time_limit - 1e-9:
                self._end(stamp, "time_limit")

    def _add(self, topic, stamp, seq, row, gated=True):
        with self._lock:
            taken = self._take(topic, stamp, seq, gated)
            if taken:
                self._rows.setdefault(topic, []).append((stamp,) + row)
            return taken

    def clearance(self, stamp, distance, seq=None):
        self._add("clearance", stamp, seq, (distance,))

    def command(self, stamp, speed, curvature, seq=None):
        self._add("cmd", stamp, seq, (speed, curvature))

    def dcx(self, stamp, speed, curvature, seq=None):
        self._add("dcx", stamp, seq, (speed, curvature))

    def collision(self, stamp, what, x, y, speed, seq=None):
        # Sparse: the message before may be seeds ago (and a contact's count runs on), so no gate; the runner's
        # wait for clearance, of the same publisher, at the hold stands for it.
        if self._add("collisions", stamp, seq, (what, x, y, speed), gated=False) and self._stop_at_collision:
            with self._lock:
                self._end(stamp, "collision")

    def actors(self, stamp, states, seq=None):
        """states: [(name, x, y)]."""
        self._add("actors", stamp, seq, (states,))

    def finish(self):
        """The seed's Track, times since its start (end: where it ended, or at the newest ground_truth,
        "stopped", if it was stopped otherwise)."""
        with self._lock:
            track, t0 = self._track, self._start if self._start is not None else 0.0
            self._track = None
            end = self._end_stamp if self._end_stamp is not None else math.inf

            def kept(rows):  # from the start to the end (what came before the end did on its own link)
                return [r for r in rows if t0 - 1e-9 <= r[0] <= end + 1e-9]
            for topic in ("gt", "clearance", "collisions", "cmd", "dcx"):
                setattr(track, topic, [(r[0] - t0,) + r[1:] for r in kept(self._rows.get(topic, []))])
            for stamp, states in kept(self._rows.get("actors", [])):
                for name, x, y in states:
                    track.actors.setdefault(name, []).append((stamp - t0, x, y))
            if self._end_stamp is not None:
                track.end, track.end_reason = self._end_stamp - t0, self._end_reason
            else:
                track.end, track.end_reason = (track.gt[-1][0] if track.gt else 0.0), "stopped"
            return track
