#!/usr/bin/env python3
"""Exact participation (docs/fleets.md, "Guidance in the loop"): an external rospy node in closed loop
(scripts/lockstep_guidance: reads scan and odom, commands cmd) with a random compute delay of 1 to 30 ms of
wall time per answer, flat out. Three runs through the client helper, the third at real time,
give byte-identical ground_truth and cmd; without participation two runs of the same differ (the control:
the test can fail). Killing the
participant then stops time with an ERROR naming it."""
import json
import os
import signal
import sys
import time
import unittest

import xmlrpc.client

import rosgraph.masterapi
import rospy
import rostest
from rosgraph_msgs.msg import Log

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lockstep_test_helpers import Launch, Recorder, start_clock, wait_for  # noqa: E402

UNTIL = 3.0       # s of simulated time the guidance answers up to (time starts at 1 s)
CONTROL_UNTIL = 20.0
TOPICS = ["/romeo1/ground_truth", "/romeo1/cmd"]
STATS = "/tmp/romeo_participant_exact.json"


def run(mode, seed, until, log, kill=False, factor=0):
    """One closed-loop run; returns (recorder, launch output, what the kill showed, the guidance's counts)."""
    participants = "[/guidance]" if mode == "exact" else "[]"
    rec = Recorder(TOPICS)
    if os.path.exists(STATS):
        os.remove(STATS)
    args = ["romeo", "closed_loop.launch", "mode:=" + mode, "participants:=" + participants, "delay_min:=0.001",
            "delay_max:=0.03", "delay_seed:=%d" % seed, "all_sensors:=true", "stats_at:=%g" % until,
            "stats:=" + STATS, "real_time_factor:=%g" % factor]
    killed = None
    with Launch(args, log) as launch:
        assert wait_for(rec.connected, 60.0), "the recorder did not connect:\n" + launch.output()[-2000:]
        start_clock()
        # ground_truth every 0.01 s: past `until` plus the lag, every command up to `until` has taken effect.
        # (Not in the lockstep, flat out, this recorder falls behind: the clock says when.)
        done = (lambda: rec.latest("/romeo1/ground_truth") >= until + 0.2) if mode == "exact" else \
            (lambda: rec.clock >= until + 0.2)
        wait_for(done, 120.0)
        wait_for(lambda: os.path.exists(STATS), 10.0)
        if kill:
            killed = kill_guidance(rec)
    rec.close()
    stats = None
    if os.path.exists(STATS):  # renamed into place whole by the guidance
        with open(STATS) as f:
            stats = json.load(f)
    return rec, launch.output(), killed, stats


def kill_guidance(rec):
    """SIGKILL to the guidance (its pid from its XML-RPC): the clock must hold and name it in an ERROR."""
    uri = rosgraph.masterapi.Master(rospy.get_name()).lookupNode("/guidance")
    pid = xmlrpc.client.ServerProxy(uri).getPid(rospy.get_name())[2]
    os.kill(pid, signal.SIGKILL)
    found = wait_for(lambda: [m for lvl, _, m in list(rec.logs) if lvl == Log.ERROR and "'/guidance'" in m], 10.0)
    before = rec.clock
    time.sleep(1.5)  # stall_report 1 s: time stays where the ERROR found it
    return found, before, rec.clock


class ExactParticipation(unittest.TestCase):
    def test_three_runs_identical_and_the_control_differs(self):
        runs = []
        for i in range(3):
            # The third at real time: there the node answers before the clock has reached t + lag (flat out it
            # answers later), and its command must still wait for it.
            rec, out, killed, stats = run("exact", seed=i, until=UNTIL, log="/tmp/romeo_participant_exact_%d.log" % i,
                                          kill=(i == 2), factor=1 if i == 2 else 0)
            gt = rec.upto("/romeo1/ground_truth", UNTIL + 0.05)
            cmd = rec.upto("/romeo1/cmd", UNTIL)
            # Every message of the run, none lost on the way to this recorder.
            self.assertEqual([m[0] for m in gt], list(range(len(gt))), "ground_truth seq has gaps")
            self.assertGreaterEqual(len(gt), 200, out[-3000:])
            self.assertEqual(len(cmd), round((UNTIL - 1.0) / 0.05) + 1, "a command per period up to %g s" % UNTIL)
            # The guidance received every message of its twelve inputs, from seq 0, without a gap.
            self.assertIsNotNone(stats, "the guidance wrote no stats:\n" + out[-3000:])
            self.assertEqual(len(stats), 12)
            for topic, s in stats.items():
                self.assertEqual((s["first_seq"], s["gaps"], s["received"]), (0, 0, s["last_seq"] + 1), topic)
            runs.append((gt, cmd))
            if killed:
                errors, before, after = killed
                self.assertTrue(errors, "no ERROR naming '/guidance' after it was killed (%d log lines: %s)"
                                % (len(rec.logs), rec.logs[-3:]))
                self.assertIn("does not answer", errors[0])
                self.assertEqual(before, after, "simulated time went on without the killed participant")
        speeds = [m[2] for m in runs[0][1]]
        self.assertGreater(len(set(speeds)), 1, "the guidance should vary its commands (it reads its inputs)")
        for i in (1, 2):
            self.assertEqual(runs[i][1], runs[0][1], "cmd differs between exact runs 0 and %d" % i)
            self.assertEqual(runs[i][0], runs[0][0], "ground_truth differs between exact runs 0 and %d" % i)

        controls = []
        for i in range(2):
            rec, out, _, _ = run("plain", seed=i, until=CONTROL_UNTIL, log="/tmp/romeo_participant_control_%d.log" % i)
            controls.append(rec.upto("/romeo1/cmd", CONTROL_UNTIL))
        self.assertTrue(controls[0] and controls[1], "the control's guidance never answered")
        self.assertNotEqual(controls[0], controls[1], "without participation two runs gave the same commands")


if __name__ == "__main__":
    rospy.init_node("participant_exact_test", disable_signals=True)
    rostest.rosrun("romeo", "participant_exact", ExactParticipation)
