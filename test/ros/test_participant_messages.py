#!/usr/bin/env python3
"""No dropped messages (docs/fleets.md, "Guidance in the loop"): an ordinary rospy node (scripts/lockstep_guidance,
mode plain: a command for each odom message), made a topic participant by the clock's wait_for_topics and
nothing else, receives every scan, sonar, gps and gyro message flat out: its header.seq counts run from 0
without a gap (what it received is what was published). Killing it then stops time with an ERROR naming it.
Run without wait_for_topics, the same node loses messages flat out (the control, by hand: docs/testing.md)."""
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

UNTIL = 11.0  # s of simulated time (time starts at 1 s)
STATS = "/tmp/romeo_participant_messages.json"
# lag 0.1 s: the node answers from odom, whose first message (1.05 s) is published once the gyro has passed
# it (1.06 s): the start time it owes is answered with the clock at 1.07 s (docs/fleets.md, the rule for lag).
WAIT = os.environ.get("ROMEO_WAIT_FOR_TOPICS", "[{topic: /romeo1/cmd, period: 0.05, lag: 0.1}]")
RATES = {"scan": 10, "gps/fix": 5, "gyro": 50, "odom": 20}
RATES.update({"sonar/%d" % i: 10 for i in range(8)})


class EveryMessage(unittest.TestCase):
    def test_every_message_flat_out_then_killed(self):
        if os.path.exists(STATS):
            os.remove(STATS)
        rec = Recorder([])
        args = ["romeo", "closed_loop.launch", "mode:=plain", "participants:=[]", "wait_for_topics:=" + WAIT,
                "all_sensors:=true", "stats_at:=%g" % UNTIL, "stats:=" + STATS]
        with Launch(args, "/tmp/romeo_participant_messages.log") as launch:
            self.assertTrue(wait_for(lambda: rospy.get_published_topics("/guidance") is not None and
                                     rec.subs[1].get_num_connections() > 0, 30.0))
            # The guidance subscribed to every sensor before time starts.
            master = rosgraph.masterapi.Master(rospy.get_name())
            self.assertTrue(wait_for(lambda: sum(1 for t, subs in master.getSystemState()[1]
                                                 if "/guidance" in subs and t.startswith("/romeo1/")) == 12, 30.0))
            # ... and connected: registered is not yet connected, and flat out the whole run can be over
            # before a late link is up (the manager's bus info lists its links to the guidance).
            manager = xmlrpc.client.ServerProxy(master.lookupNode("/romeo1/manager"))
            self.assertTrue(wait_for(lambda: len({c[4] for c in manager.getBusInfo(rospy.get_name())[2]
                                                  if c[1] == "/guidance" and c[2] == "o" and
                                                  c[4].startswith("/romeo1/")}) == 12, 30.0),
                            "the guidance's inputs did not all connect")
            t0 = time.monotonic()
            start_clock()
            self.assertTrue(wait_for(lambda: os.path.exists(STATS), 120.0), launch.output()[-3000:])
            wall = time.monotonic() - t0
            with open(STATS) as f:
                stats = json.load(f)
            for name, rate in RATES.items():
                s = stats.get("/romeo1/" + name)
                self.assertIsNotNone(s, "nothing received on " + name)
                self.assertEqual(s["first_seq"], 0, name + ": the first message was not seq 0")
                self.assertEqual(s["gaps"], 0, name + ": messages lost on the way")
                self.assertEqual(s["received"], s["last_seq"] + 1, name)
                # Written when the node answers UNTIL, on odom's message of that time: the other topics'
                # messages of that same time come on connections of their own and may still be on the way.
                self.assertGreaterEqual(s["received"], (UNTIL - 1.0) * rate - 1, name + ": too few")
            print("every message of %g s of simulated time in %.1f s of wall time: %s" %
                  (UNTIL - 1.0, wall, {k: v["received"] for k, v in stats.items()}))
            uri = master.lookupNode("/guidance")
            os.kill(xmlrpc.client.ServerProxy(uri).getPid(rospy.get_name())[2], signal.SIGKILL)
            errors = wait_for(lambda: [m for lvl, _, m in list(rec.logs)
                                       if lvl == Log.ERROR and "topic participant '/romeo1/cmd'" in m], 10.0)
            self.assertTrue(errors, "no ERROR naming the killed participant's topic")
            self.assertIn("does not answer", errors[0])
            t = rec.clock
            time.sleep(1.5)
            self.assertEqual(rec.clock, t, "simulated time went on without the killed participant")
        rec.close()


if __name__ == "__main__":
    rospy.init_node("participant_messages_test", disable_signals=True)
    rostest.rosrun("romeo", "participant_messages", EveryMessage)
