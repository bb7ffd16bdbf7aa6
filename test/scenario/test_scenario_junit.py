#!/usr/bin/python3
"""The scenario runner's JUnit XML (romeo.scenario.junit), without a master: what Debian's catkin_test_results
(run on the written files) and rostest's reader (rosunit.junitxml) count is a test per (seed, criterion) and a
failure per verdict that is not the expected one, once, for one scenario and for several in a file.
Usage: test_scenario_junit.py [--junit FILE]."""
import os
import re
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ElementTree

import unit_main  # noqa: F401  (puts this tree's src/ on the path)
from romeo.scenario import junit
from romeo.scenario.criteria import Result


def results():
    """3 seeds x 3 criteria; seed 1 collides, seed 2 collides and exceeds the speed (3 failed verdicts)."""
    out = {}
    for seed in (0, 1, 2):
        out[seed] = [Result("reach_goal", True, 30.0, 30.0, "seed %d: reach_goal at t=30.00 s <= 45.00 s" % seed),
                     Result("no_collision", seed == 0, 0 if seed == 0 else 1, None if seed == 0 else 12.3,
                            "seed %d: no_collision: hit walker & <cart> at t=12.30 s" % seed),
                     Result("max_speed", seed != 2, 2.5 if seed == 2 else 1.5, 4.0, "seed %d: max_speed" % seed)]
    return out


def catkin_test_results(folder):
    """(exit status, tests, errors, failures) as catkin_test_results prints its summary."""
    out = subprocess.run(["catkin_test_results", folder], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         universal_newlines=True)
    m = re.search(r"Summary: (\d+) tests, (\d+) errors, (\d+) failures", out.stdout)
    assert m, out.stdout
    return (out.returncode,) + tuple(int(g) for g in m.groups())


class JUnit(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.path = os.path.join(self.dir.name, "scenario-pedestrian.xml")

    def tearDown(self):
        self.dir.cleanup()

    def test_catkin_test_results_counts_a_case_per_seed_and_criterion(self):
        junit.write(self.path, [("pedestrian", junit.cases(results()))])
        self.assertEqual(catkin_test_results(self.dir.name), (1, 9, 0, 3))
        root = ElementTree.parse(self.path).getroot()
        failed = [c.get("name") for c in root.iter("testcase") if c.find("failure") is not None]
        self.assertEqual(failed, ["seed_1.no_collision", "seed_2.no_collision", "seed_2.max_speed"])
        self.assertEqual(root.find("testcase[@name='seed_1.no_collision']/failure").get("message"),
                         "seed 1: no_collision: hit walker & <cart> at t=12.30 s")

    def test_expected_failures_pass_and_an_unexpected_pass_fails(self):
        junit.write(self.path, [("pedestrian", junit.cases(results(), expected_failures=["no_collision"]))])
        # seed 0 did not collide (expected to): 1 failure; seed 2's max_speed: 1 failure
        self.assertEqual(catkin_test_results(self.dir.name), (1, 9, 0, 2))
        root = ElementTree.parse(self.path).getroot()
        self.assertEqual(root.find("testcase[@name='seed_0.no_collision']/failure").get("message"),
                         "expected to fail, passed: seed 0: no_collision: hit walker & <cart> at t=12.30 s")
        self.assertIsNotNone(root.find("testcase[@name='seed_1.no_collision']/system-out"))

    def test_all_passing_exits_zero(self):
        only = {s: [r for r in rs if r.passed] for s, rs in results().items()}
        junit.write(self.path, [("pedestrian", junit.cases(only))])
        self.assertEqual(catkin_test_results(self.dir.name), (0, 6, 0, 0))

    def test_several_scenarios_in_one_file_are_counted_once(self):
        junit.write(self.path, [("pedestrian", junit.cases(results())), ("gate", junit.cases({5: results()[2]}))])
        self.assertEqual(catkin_test_results(self.dir.name), (1, 12, 0, 5))

    def test_rostests_reader_counts_the_same(self):
        import rosunit.junitxml
        for suites, want in (([("pedestrian", junit.cases(results()))], (9, 0, 3)),
                             ([("a", junit.cases(results())), ("b", junit.cases(results()))], (18, 0, 6))):
            junit.write(self.path, suites)
            r = rosunit.junitxml.read(self.path, "scenario")
            self.assertEqual((r.num_tests, r.num_errors, r.num_failures), want)


if __name__ == "__main__":
    sys.exit(unit_main.main("romeo.scenario_junit", [JUnit], __doc__))
