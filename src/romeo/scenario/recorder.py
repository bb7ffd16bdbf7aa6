"""What the runner records of a seed, without ROS: the messages of the vehicle under test as plain values,
sorted into the seed they belong to, and when the seed ends (the goal reached, a collision when that ends
a seed, or the time limit). Called from the subscribers' threads; the runner waits on `ended`.

A reset restarts simulated time, so messages of the seed before may still arrive after the next one has
begun. Before a reset the runner pauses and waits until the last ground_truth (stamped at the hold) is in:
no ground_truth of the seed before is on its way. The other topics come in their own links: a message
counts for the seed if it is stamped at most LATE after the newest ground_truth of the seed (what is
published in a step arrives before or after that step's ground_truth, never a second later)."""
import math
import threading

from romeo.scenario.criteria import in_goal
from romeo.scenario.track import Track

LATE = 0.1  # s of simulated time a message of the other topics may run ahead of the seed's ground_truth


def yaw_of(qx, qy, qz, qw):
    """REP-103 yaw (rad) of a quaternion."""
    return math.atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))


class Recorder:
    """begin(seed, start) a seed, feed it, finish() -> Track. Times in: s of simulated time (stamps)."""

    def __init__(self, scenario, stop_at_collision):
        self._scenario, self._stop_at_collision = scenario, stop_at_collision
        self._lock = threading.Lock()
        self._track = None
        self.ended = threading.Event()
        self.newest = None  # the newest ground_truth stamp of the seed (s), None before the first

    def begin(self, seed, start):
        with self._lock:
            self._track, self._start, self.newest = Track(seed), start, None
            self.ended.clear()

    def _accepts(self, stamp):
        return self._track is not None and stamp <= (self.newest if self.newest is not None else self._start) + LATE

    def _end(self, t, reason):
        if self._track.end is None:
            self._track.end, self._track.end_reason = t, reason
            self.ended.set()

    def ground_truth(self, stamp, x, y, yaw, speed, yaw_rate):
        with self._lock:
            if self._track is None or stamp < self._start or (self.newest is not None and stamp <= self.newest):
                return  # of a seed before (the runner waited for its last one) or a duplicate
            self.newest = stamp
            t = stamp - self._start
            if self._track.end is None:
                self._track.gt.append((t, x, y, yaw, speed, yaw_rate))
                goal = self._scenario.goal
                if goal is not None and in_goal(goal, x, y):
                    self._end(t, "goal")
                elif t >= self._scenario.time_limit - 1e-9:
                    self._end(t, "time_limit")

    def _add(self, stamp, name, row):
        with self._lock:
            if self._accepts(stamp) and stamp >= self._start:
                t = stamp - self._start
                if self._track.end is None or t <= self._track.end + 1e-9:
                    getattr(self._track, name).append((t,) + row)

    def clearance(self, stamp, distance):
        self._add(stamp, "clearance", (distance,))

    def command(self, stamp, speed, curvature):
        self._add(stamp, "cmd", (speed, curvature))

    def dcx(self, stamp, speed, curvature):
        self._add(stamp, "dcx", (speed, curvature))

    def collision(self, stamp, what, x, y, speed):
        self._add(stamp, "collisions", (what, x, y, speed))
        with self._lock:
            if self._stop_at_collision and self._track is not None and self._track.collisions:
                self._end(self._track.collisions[0][0], "collision")

    def actors(self, stamp, states):
        """states: [(name, x, y)]."""
        with self._lock:
            if self._accepts(stamp) and stamp >= self._start:
                t = stamp - self._start
                if self._track.end is None or t <= self._track.end + 1e-9:
                    for name, x, y in states:
                        self._track.actors.setdefault(name, []).append((t, x, y))

    def finish(self):
        """The seed's Track (end: where it ended, or the newest ground_truth if it was stopped otherwise)."""
        with self._lock:
            track, self._track = self._track, None
            if track.end is None:
                track.end, track.end_reason = (track.gt[-1][0] if track.gt else 0.0), "stopped"
            return track
