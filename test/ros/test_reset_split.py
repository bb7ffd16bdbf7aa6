#!/usr/bin/env python3
"""sim_clock/reset in a fleet split over two managers (reset_split.test): the launch's run with seed 3, a reset
to seed 5 and one back to seed 3. The runs with seed 3 give byte-identical streams in both managers (header.seq
apart), the other managers' vehicles included: 21 (fleet_manager_a) sees 22 (fleet_manager_b) in its scan and
both report their head-on contact at the same time in each run; the run with seed 5 differs."""
import os
import sys
import threading
import unittest

import rospy
import rostest

from romeo.srv import ResetSimulation, StepSimulation

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lockstep_test_helpers import Recorder, runs_of, unnumbered, wait_for  # noqa: E402

T = 4.0      # s: the runs are compared up to here (time starts at 1 s; the contact is at about 3.2 s)
AFTER = 4.5  # s: each run goes on to here, so that every message up to T is in
CLOCK = "/fleet_manager_a/sim_clock/"
TOPICS = ["/romeo21/ground_truth", "/romeo21/odom", "/romeo21/scan", "/romeo21/gps/fix", "/romeo21/collision",
          "/romeo22/ground_truth", "/romeo22/odom", "/romeo22/scan", "/romeo22/gps/fix", "/romeo22/collision",
          "/romeo24/sonar/0"]
NOISY = ["/romeo21/scan", "/romeo22/gps/fix"]


class ResetSplit(unittest.TestCase):
    def test_reset_replays_the_launch_in_both_managers(self):
        rec = Recorder(TOPICS)
        self.assertTrue(wait_for(rec.connected, 60.0), "the recorder did not connect")
        rospy.wait_for_service(CLOCK + "step", 60.0)
        step = rospy.ServiceProxy(CLOCK + "step", StepSimulation)
        reset = rospy.ServiceProxy(CLOCK + "reset", ResetSimulation)
        steps = round((AFTER - 1.0) / 0.01)
        # Held before it starts: the launch's own run, from its first message.
        first = {}
        asker = threading.Thread(target=lambda: first.update(r=step(steps=steps)))
        asker.start()
        from std_srvs.srv import Empty
        rospy.wait_for_service(CLOCK + "start", 30.0)
        rospy.ServiceProxy(CLOCK + "start", Empty)()
        asker.join(90.0)
        self.assertTrue(first.get("r") and first["r"].success, str(first))

        def finish_run(n):
            """Waits until every stamped stream's run n has a message after T: all up to T are in."""
            def done():
                with rec.lock:
                    return all(len(runs_of(rec.messages[t])) > n and runs_of(rec.messages[t])[n][-1][1] > T * 1e9
                               for t in TOPICS if not t.endswith("collision"))
            self.assertTrue(wait_for(done, 30.0), "run %d did not reach %g s on every topic: %s" % (
                n, T, {t: [len(r) for r in runs_of(rec.messages[t])] for t in TOPICS}))

        finish_run(0)
        for n, seed in enumerate([5, 3], start=1):
            r = reset(use_seed=True, seed=seed)
            self.assertTrue(r.success, r.message)
            self.assertAlmostEqual(r.held_at.to_sec(), 1.0, places=9)
            s = step(steps=steps)
            self.assertTrue(s.success, s.message)
            self.assertAlmostEqual(s.held_at.to_sec(), AFTER, places=9)
            finish_run(n)

        with rec.lock:
            runs = {t: runs_of(rec.messages[t]) for t in TOPICS}
        # The head-on contact, reported by both: one begin in each run (it does not end: both stop), at one
        # time, the same bytes in the launch's run and the second reset's.
        contacts = {t: rec.messages[t] for t in ("/romeo21/collision", "/romeo22/collision")}
        for t, c in contacts.items():
            self.assertEqual(len(c), 3, "%s: %s" % (t, [m[1] for m in c]))
            self.assertEqual(unnumbered(c[2:], AFTER), unnumbered(c[:1], AFTER), t)
        contact = contacts["/romeo21/collision"][0][1]
        self.assertGreater(contact, 2.5e9)
        self.assertLess(contact, T * 1e9)
        self.assertEqual([m[1] for c in contacts.values() for m in c], [contact] * 6)
        for t in (t for t in TOPICS if not t.endswith("collision")):
            self.assertEqual(len(runs[t]), 3, "%s: %d runs" % (t, len(runs[t])))
            fresh = unnumbered(runs[t][0], T)
            self.assertGreater(len(fresh), 0, t)
            again = unnumbered(runs[t][2], T)
            self.assertEqual(len(again), len(fresh), "%s: the second reset to seed 3 has %d messages up to %g s, the "
                             "launch's %d" % (t, len(again), T, len(fresh)))
            for i, (a, b) in enumerate(zip(fresh, again)):
                self.assertTrue(a == b, "%s: message %d (%.3f s) of the reset's run differs from the launch's" % (
                    t, i, runs[t][0][i][1] * 1e-9))
            seqs = [m[0] for run in runs[t] for m in run]
            self.assertEqual(seqs, sorted(set(seqs)), t + ": header.seq repeats or goes back")
        for t in NOISY:
            self.assertTrue(unnumbered(runs[t][1], T) != unnumbered(runs[t][0], T), t + ": seed 5 gave seed 3's")
        rec.close()


if __name__ == "__main__":
    rospy.init_node("reset_split_test", disable_signals=True)
    rostest.rosrun("romeo", "reset_split", ResetSplit)
