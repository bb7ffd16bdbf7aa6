#!/usr/bin/env python3
"""The example guidance (path_follower) drives a short path on the campus (from the start up the avenue,
a 2 m jog to the east, on towards the library) to its end, on ground truth: it ends within 0.3 m of the end,
at rest, and never leaves the path by more than 0.5 m. Two runs of the same seed give the same cmd stream
byte for byte: its tf lookup (map -> odom at the odom stamp) does not depend on when /tf arrived."""
import os
import sys
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from path_follower_helpers import Run, cross_track  # noqa: E402

PATH = [(0.0, 0.0), (0.0, 6.0), (2.0, 10.0), (2.0, 15.0)]
UNTIL = 20.0  # s of simulated time (time starts at 1 s); the vehicle is at rest by about 15 s


class Reach(unittest.TestCase):
    def test_reaches_the_end_and_replays(self):
        runs = [Run(PATH, UNTIL, "/tmp/romeo_path_follower_reach_%d.log" % i) for i in range(2)]
        first = runs[0]
        t, x, y, v = first.at(UNTIL)
        end = PATH[-1]
        dist = ((x - end[0]) ** 2 + (y - end[1]) ** 2) ** 0.5
        self.assertLess(dist, 0.3, "ended at (%.3f, %.3f), %.3f m from the end %s" % (x, y, dist, end))
        self.assertLess(abs(v), 0.02, "still moving at %.3f m/s at %.2f s" % (v, t))
        worst = max((cross_track(PATH, s[1], s[2]), s[0]) for s in first.truth if s[0] <= UNTIL)
        self.assertLess(worst[0], 0.5, "%.3f m off the path at %.2f s" % worst)
        # It moved at the speed it was allowed: 2 m/s on the straight (the path's max_speed).
        self.assertGreater(max(s[3] for s in first.truth), 1.9)
        self.assertEqual(first.collisions, [])
        a, b = (r.cmd_upto(UNTIL) for r in runs)
        self.assertGreater(len(a), (UNTIL - 1.0) / 0.05 - 2)
        self.assertEqual(len(a), len(b))
        diff = [i for i, (p, q) in enumerate(zip(a, b)) if p != q]
        self.assertEqual(diff, [], "cmd differs from message %s on (stamp %s)" % (diff[:1], a[diff[0]][0] if diff else ""))


if __name__ == "__main__":
    rospy.init_node("test_path_follower_reach")
    rostest.rosrun("romeo", "path_follower_reach", Reach, sys.argv)
