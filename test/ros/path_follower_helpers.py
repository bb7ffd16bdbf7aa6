"""What the path_follower rostests share: one run of path_follower_run.launch with a path published latched on
/romeo1/reference_path, recording ground truth (decoded), collisions and the raw bytes of every cmd."""
import math
import os
import sys
import threading

import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry, Path
from romeo.msg import Collision

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lockstep_test_helpers import Launch, start_clock, wait_for  # noqa: E402

FRONT = 2.195  # m, the body's front ahead of base_link (urdf/romeo.urdf)


def path_message(points):
    p = Path()
    p.header.frame_id = "map"
    for x, y in points:
        ps = PoseStamped()
        ps.header.frame_id = "map"
        ps.pose.position.x, ps.pose.position.y = x, y
        ps.pose.orientation.w = 1.0
        p.poses.append(ps)
    return p


def cross_track(points, x, y):
    """Distance (m) of (x, y) to the polyline."""
    best = float("inf")
    for (ax, ay), (bx, by) in zip(points, points[1:]):
        dx, dy = bx - ax, by - ay
        u = max(0.0, min(1.0, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy)))
        best = min(best, math.hypot(ax + u * dx - x, ay + u * dy - y))
    return best


class Run:
    """One run: truth [(t, x, y, v)], collisions [(t, event, what, x, y)], cmd [(stamp_ns, bytes)]."""

    def __init__(self, points, until, log, launch_args=()):
        self.lock = threading.Lock()
        self.truth, self.collisions, self.cmd = [], [], []
        pub = rospy.Publisher("/romeo1/reference_path", Path, queue_size=1, latch=True)
        pub.publish(path_message(points))
        subs = [rospy.Subscriber("/romeo1/ground_truth", Odometry, self._truth, queue_size=None, tcp_nodelay=True),
                rospy.Subscriber("/romeo1/collision", Collision, self._collision, queue_size=None),
                rospy.Subscriber("/romeo1/cmd", rospy.AnyMsg, self._cmd, queue_size=None, tcp_nodelay=True)]
        with Launch(["romeo", "path_follower_run.launch"] + list(launch_args), log) as launch:
            ok = wait_for(lambda: all(s.get_num_connections() > 0 for s in subs), 60.0)
            assert ok, "no connection to the simulation:\n" + launch.output()[-3000:]
            start_clock(60.0)
            # In the lockstep the clock waits for the follower; the recorder is behind at most by its queue.
            done = wait_for(lambda: self.latest() >= until and self.latest_cmd() >= until, 240.0)
            self.output = launch.output()
            assert done, "the run did not reach %.1f s (at %.2f s):\n%s" % (until, self.latest(), self.output[-3000:])
        for s in subs:
            s.unregister()
        pub.unregister()

    def _truth(self, m):
        with self.lock:
            self.truth.append((m.header.stamp.to_sec(), m.pose.pose.position.x, m.pose.pose.position.y,
                               m.twist.twist.linear.x))

    def _collision(self, m):
        with self.lock:
            self.collisions.append((m.header.stamp.to_sec(), m.event, m.what, m.point.x, m.point.y))

    def _cmd(self, m):
        b = m._buff
        stamp = int.from_bytes(b[4:8], "little") * 10**9 + int.from_bytes(b[8:12], "little")
        with self.lock:
            self.cmd.append((stamp, bytes(b)))

    def latest(self):
        with self.lock:
            return self.truth[-1][0] if self.truth else 0.0

    def latest_cmd(self):
        with self.lock:
            return self.cmd[-1][0] * 1e-9 if self.cmd else 0.0

    def at(self, t):
        """The true state (t, x, y, v) at the first stamp >= t."""
        with self.lock:
            return next(s for s in self.truth if s[0] >= t - 1e-9)

    def cmd_upto(self, t):
        with self.lock:
            return [c for c in self.cmd if c[0] <= round(t * 1e9)]
