#!/usr/bin/env python3
"""sim_clock/reset and set_pose (docs/topics.md#run-time-control) in a closed loop: one vehicle on simulated
time flat out with its actors, and scripts/lockstep_guidance in the loop as an exact participant (a random
1-30 ms of compute per answer). The launch's run with seed 3 (a fresh launch), a reset to seed 5 and a reset
back to seed 3, and a reset with no seed: the runs with seed 3 give byte-identical streams on every topic
(header.seq apart, which counts on), the one with seed 5 differs. Then set_pose puts the vehicle at rest
elsewhere: the truth jumps there, the odometry does not."""
import math
import os
import sys
import threading
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry

from romeo.msg import TruthBatch
from romeo.srv import ResetSimulation, SetPose, StepSimulation

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lockstep_test_helpers import Launch, Recorder, runs_of, start_clock, unnumbered, wait_for  # noqa: E402

T = 3.0      # s: the runs are compared up to here (time starts at 1 s)
AFTER = 4.07  # s: each run goes on to here, so that every message up to T is in (each topic is in order); off
              # the guidance's 0.05 s grid, so that it holds inputs of the old run not yet announced at a reset
NS = "/romeo1/"
TOPICS = [NS + t for t in ("ground_truth", "ground_truth_batch", "odom", "dcx", "joint_states", "scan", "gps/fix", "gps/vel", "gyro",
                           "sonar/0", "sonar/4", "clearance", "cmd")] + ["/actors/states"]
NOISY = [NS + "scan", NS + "gps/fix", NS + "gyro"]


class ResetReplay(unittest.TestCase):
    def test_reset_replays_a_fresh_launch_and_set_pose_teleports(self):
        rec = Recorder(TOPICS)
        log = "/tmp/romeo_reset_replay.log"
        with Launch(["romeo", "closed_loop.launch", "seed:=3", "delay_min:=0.001", "delay_max:=0.03"], log) as launch:
            self.assertTrue(wait_for(rec.connected, 60.0), "the recorder did not connect:\n" + launch.output()[-3000:])
            rospy.wait_for_service("/sim_clock/step", 30.0)
            step = rospy.ServiceProxy("/sim_clock/step", StepSimulation)
            reset = rospy.ServiceProxy("/sim_clock/reset", ResetSimulation)
            # Held before it starts: the launch's own run, from its first message.
            first = {}
            asker = threading.Thread(target=lambda: first.update(r=step(steps=round((AFTER - 1.0) / 0.01))))
            asker.start()
            start_clock()
            asker.join(60.0)
            self.assertTrue(first.get("r") and first["r"].success, "%s\n%s" % (first, launch.output()[-3000:]))

            def finish_run(n):
                """Waits until every topic's run n has a message after T: all up to T are in."""
                def done():
                    return all(len(runs_of(rec.messages[t])) > n and runs_of(rec.messages[t])[n][-1][1] > T * 1e9
                               for t in TOPICS if t != NS + "cmd") and \
                        len(runs_of(rec.messages[NS + "cmd"])) > n
                self.assertTrue(wait_for(done, 30.0), "run %d did not reach %g s on every topic: %s" % (
                    n, T, {t: [len(r) for r in runs_of(rec.messages[t])] for t in TOPICS}))

            finish_run(0)
            for n, (use_seed, seed) in enumerate([(True, 5), (True, 3), (False, 0)], start=1):
                r = reset(use_seed=use_seed, seed=seed)
                self.assertTrue(r.success, r.message)
                self.assertAlmostEqual(r.held_at.to_sec(), 1.0, places=9)
                s = step(steps=round((AFTER - 1.0) / 0.01))
                self.assertTrue(s.success, s.message)
                self.assertAlmostEqual(s.held_at.to_sec(), AFTER, places=9)
                finish_run(n)

            with rec.lock:
                runs = {t: runs_of(rec.messages[t]) for t in TOPICS}
            for t in TOPICS:
                self.assertEqual(len(runs[t]), 4, "%s: %d runs" % (t, len(runs[t])))
                fresh = unnumbered(runs[t][0], T)
                self.assertGreater(len(fresh), 0, t)
                for n in (2, 3):
                    again = unnumbered(runs[t][n], T)
                    self.assertEqual(len(again), len(fresh), "%s: run %d has %d messages up to %g s, the launch's %d"
                                     % (t, n, len(again), T, len(fresh)))
                    for i, (a, b) in enumerate(zip(fresh, again)):
                        self.assertTrue(a == b, "%s: message %d of run %d differs from the fresh launch's" % (t, i, n))
                # header.seq counts on across a reset: no number is seen twice.
                seqs = [m[0] for run in runs[t] for m in run]
                self.assertEqual(seqs, sorted(set(seqs)), t + ": header.seq repeats or goes back")
            for t in NOISY:
                self.assertTrue(unnumbered(runs[t][1], T) != unnumbered(runs[t][0], T), t + ": seed 5 gave seed 3's")
            self.batches_are_ground_truth(runs[NS + "ground_truth_batch"][0], runs[NS + "ground_truth"][0],
                                          runs[NS + "dcx"][0])
            # The guidance varies its commands (it reads its inputs), so equal commands say something.
            self.assertGreater(len(set(unnumbered(runs[NS + "cmd"][0], T))), 3)

            # set_pose, held at AFTER: the vehicle is there, at rest, from the next step on; odom does not jump.
            odom_before = rec.messages[NS + "odom"][-1]
            truth_before = rec.messages[NS + "ground_truth"][-1]
            sp = rospy.ServiceProxy(NS + "set_pose", SetPose)(x=12.0, y=-3.0, yaw=math.pi / 2)
            self.assertTrue(sp.success, sp.message)
            self.assertTrue(step(steps=10).success)  # odom of t waits for the gyro after t (time-exact integration)
            self.assertTrue(wait_for(lambda: rec.messages[NS + "ground_truth"][-1][1] >= round((AFTER + 0.05) * 1e9) and
                                     rec.messages[NS + "odom"][-1][1] >= round((AFTER + 0.05) * 1e9), 10.0),
                            "after set_pose: ground_truth up to %d ns, odom up to %d ns" % (
                                rec.messages[NS + "ground_truth"][-1][1], rec.messages[NS + "odom"][-1][1]))
        rec.close()
        with rec.lock:
            after = [m for m in rec.messages[NS + "ground_truth"] if m[1] > round(AFTER * 1e9)]
            odom_after = rec.messages[NS + "odom"][-1]
        first = decoded(Odometry, after[0][2])
        self.assertAlmostEqual(first.header.stamp.to_sec(), AFTER + 0.01, places=9)
        # One step of the command in force, from rest: a few mm from the pose asked for, facing it.
        self.assertLess(math.hypot(first.pose.pose.position.x - 12.0, first.pose.pose.position.y + 3.0), 0.01)
        self.assertLess(abs(math.remainder(yaw_of(first) - math.pi / 2, 2 * math.pi)), 0.01)
        self.assertLess(abs(first.twist.twist.linear.x), 0.05)
        # The wheels did not turn on the way: dead reckoning carries on from where it was (0.1 s of driving at
        # most), while the truth jumped.
        g0 = decoded(Odometry, truth_before[2])
        self.assertGreater(math.hypot(first.pose.pose.position.x - g0.pose.pose.position.x,
                                      first.pose.pose.position.y - g0.pose.pose.position.y), 5.0)
        o0, o1 = decoded(Odometry, odom_before[2]), decoded(Odometry, odom_after[2])
        self.assertLess(math.hypot(o1.pose.pose.position.x - o0.pose.pose.position.x,
                                   o1.pose.pose.position.y - o0.pose.pose.position.y), 0.2)

    def batches_are_ground_truth(self, batches, truths, dcx):
        """ground_truth_batch: each batch the five steps of a control period, ending with dcx's stamp, every
        sample what ground_truth of its stamp carries, no step missing or twice."""
        batches = [decoded(TruthBatch, m[2]) for m in batches]
        truths = {m[1]: decoded(Odometry, m[2]) for m in truths}
        self.assertEqual([b.header.stamp.to_nsec() for b in batches], [m[1] for m in dcx][:len(batches)])
        samples = []
        for b in batches:
            self.assertEqual(len(b.stamps), 5, "a batch of %d samples" % len(b.stamps))
            self.assertEqual(b.header.stamp, b.stamps[-1])
            samples += [(b.stamps[i].to_nsec(), b.x[i], b.y[i], b.yaw[i], b.speed[i], b.yaw_rate[i])
                        for i in range(len(b.stamps))]
        end = samples[-1][0]
        self.assertEqual([s[0] for s in samples], sorted(t for t in truths if t <= end))
        moved = 0
        for stamp, x, y, yaw, speed, yaw_rate in samples:
            g = truths[stamp]
            p = g.pose.pose.position
            self.assertEqual((x, y, speed, yaw_rate), (p.x, p.y, g.twist.twist.linear.x, g.twist.twist.angular.z),
                             "the sample at %d ns" % stamp)
            self.assertLess(abs(math.remainder(yaw - yaw_of(g), 2 * math.pi)), 1e-9, "the sample at %d ns" % stamp)
            moved += speed != 0.0
        self.assertGreater(moved, len(samples) // 2)  # the vehicle moves: equal samples say something


def decoded(cls, raw):
    m = cls()
    m.deserialize(raw)
    return m


def yaw_of(odom):
    q = odom.pose.pose.orientation
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


if __name__ == "__main__":
    rospy.init_node("reset_replay_test", disable_signals=True)
    rostest.rosrun("romeo", "reset_replay", ResetReplay)
