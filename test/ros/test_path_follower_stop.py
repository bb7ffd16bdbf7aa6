#!/usr/bin/env python3
"""The example guidance's laser safety stop on ground truth: a box parked on its path (the avenue's centre
line, south face at y = 9.5): with safety_stop true the vehicle stops before it (front at least 0.5 m short,
at rest, no collision); with safety_stop false it drives into it (a Collision BEGIN naming the box)."""
import os
import sys
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from path_follower_helpers import FRONT, Run  # noqa: E402

PATH = [(0.0, 0.0), (0.0, 18.0)]
FACE = 9.5      # m, the box's south face
UNTIL = 15.0    # s of simulated time: at 2 m/s it would be there by about 6 s
ACTORS = "actors:=" + os.path.join(os.path.dirname(os.path.abspath(__file__)), "path_follower_parked_box.yaml")


class Stop(unittest.TestCase):
    def test_stops_before_it_and_hits_it_without_the_stop(self):
        on = Run(PATH, UNTIL, "/tmp/romeo_path_follower_stop_on.log", [ACTORS, "safety_stop:=true"])
        self.assertEqual(on.collisions, [])
        t, x, y, v = on.at(UNTIL)
        self.assertLess(y + FRONT, FACE - 0.5, "front at y = %.3f, the box at %.1f" % (y + FRONT, FACE))
        self.assertGreater(y + FRONT, FACE - 4.0, "stopped %.2f m short: too early" % (FACE - y - FRONT))
        self.assertLess(abs(v), 0.02)
        # The speed's first-order lag decays to 0: under 1 cm in the last 3 s.
        self.assertAlmostEqual(on.at(UNTIL - 3.0)[2], y, delta=0.01, msg="still moving towards the box")
        off = Run(PATH, UNTIL, "/tmp/romeo_path_follower_stop_off.log", [ACTORS, "safety_stop:=false"])
        begins = [c for c in off.collisions if c[1] == 0]
        self.assertTrue(begins, "no collision without the safety stop")
        self.assertEqual(begins[0][2], "parked_box")
        self.assertAlmostEqual(begins[0][4], FACE, delta=0.1)


if __name__ == "__main__":
    rospy.init_node("test_path_follower_stop")
    rostest.rosrun("romeo", "path_follower_stop", Stop, sys.argv)
