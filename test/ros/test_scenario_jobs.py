#!/usr/bin/env python3
"""scenario run --jobs (docs/scenarios.md): 4 seeds of the pedestrian crossing in one runner, and the same in two
jobs (each a roscore, simulator and path_follower of its own: seeds 0 and 2 in one, 1 and 3 in the other). Each
seed's outcome is the same bit for bit (its recorded track's digest, every criterion's verdict and worst value),
although in the jobs seed 1 is the first of its launch and seed 2 follows seed 0 instead of seed 1; the JUnit
has the same cases."""
import json
import os
import subprocess
import sys
import unittest
import xml.etree.ElementTree as ET

import rostest

FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "config", "scenarios",
                    "pedestrian_crossing.yaml")
OUT = "/tmp/romeo_scenario_jobs"


def run(jobs):
    report = os.path.join(OUT, "jobs_%d" % jobs)
    junit = report + ".xml"
    p = subprocess.run(["rosrun", "romeo", "scenario", "run", FILE, "--seeds", "4", "--jobs", str(jobs), "--report",
                        report, "--junit", junit], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, timeout=240)
    with open(os.path.join(report, "results.json")) as f:
        seeds = json.load(f)["seeds"]
    cases = sorted((c.get("name"), c.find("failure") is not None) for c in ET.parse(junit).getroot().iter("testcase"))
    return p, seeds, cases, report


class Jobs(unittest.TestCase):
    def test_two_jobs_give_one_runners_outcomes(self):
        one, seeds1, cases1, _ = run(1)
        self.assertEqual(one.returncode, 0, one.stdout[-3000:])
        two, seeds2, cases2, report = run(2)
        self.assertEqual(two.returncode, 0, two.stdout[-3000:])
        self.assertIn("4 seeds in 2 jobs", two.stdout)
        for job in (0, 1):
            with open(os.path.join(report, "logs", "job_%d" % job, "outcomes.jsonl")) as f:
                self.assertEqual(len(f.read().splitlines()), 2, "job %d" % job)
        self.assertEqual([s["seed"] for s in seeds1], [0, 1, 2, 3])
        self.assertEqual([s["seed"] for s in seeds2], [0, 1, 2, 3])
        self.assertEqual(len(set(s["track_sha1"] for s in seeds1)), 4, "the seeds' tracks should differ (noise)")
        for a, b in zip(seeds1, seeds2):
            self.assertEqual(a["track_sha1"], b["track_sha1"], "seed %d: the track differs in the jobs" % a["seed"])
            self.assertEqual(a["criteria"], b["criteria"], "seed %d" % a["seed"])
            self.assertEqual((a["end"], a["end_reason"]), (b["end"], b["end_reason"]), "seed %d" % a["seed"])
        self.assertEqual(cases1, cases2)
        self.assertEqual(len(cases1), 16)  # 4 seeds x 4 criteria, all passed
        self.assertFalse(any(failed for _, failed in cases1))


if __name__ == "__main__":
    os.makedirs(OUT, exist_ok=True)
    rostest.rosrun("romeo", "scenario_jobs", Jobs, sys.argv)
