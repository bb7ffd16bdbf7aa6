#!/usr/bin/python3
"""Scenario files (romeo.scenario.schema), without a master: docs/scenarios.md's example loads as written,
and each bad file is refused with the file, the line and the field named (every problem, not only the first).
Usage: test_scenario_schema.py [--junit FILE]."""
import os
import sys
import tempfile
import unittest

import unit_main  # noqa: F401  (puts this tree's src/ on the path)
from romeo.scenario import schema

GOOD = """\
name: pedestrian_crossing
world: $(find romeo)/maps/campus.bt
actors: $(find romeo)/config/actors.yaml
vehicles:
  - {robot_id: 1, x: 0.0, y: 0.0, orientation_deg: 0.0}
system_under_test:
  launch: $(find romeo)/launch/path_follower.launch
  args: {robot: romeo1, safety_stop: true, lookahead: 2.5}
path: [[0.0, 2.0], [0.0, 15.0], [5.0, 18.0]]
goal: {x: 5.0, y: 18.0, radius: 1.5}
time_limit: 60.0
seeds: 3
criteria:
  min_clearance: 0.5
  reach_goal: 45.0
  no_collision: true
  max_cross_track_error: 0.3
  max_lateral_acceleration: 2.0
  max_speed: 2.0
  stay_inside: [[-10, -5], [10, -5], [10, 30], [-10, 30]]
expect: pass
"""


def resolve(pkg):
    if pkg != "romeo":
        raise LookupError("no package %s" % pkg)
    return "/ws/romeo"


def problems(text, old=None, new=None):
    """The problems of GOOD with `old` replaced by `new` (or of `text` as it is)."""
    if old is not None:
        assert old in text, old
        text = text.replace(old, new, 1)
    try:
        schema.parse(text, "pedestrian.yaml", resolve)
    except schema.ScenarioError as e:
        return e.problems
    raise AssertionError("accepted:\n" + text)


class Schema(unittest.TestCase):
    def test_good_file_loads_with_its_values(self):
        s = schema.parse(GOOD, "pedestrian.yaml", resolve)
        self.assertEqual(s.name, "pedestrian_crossing")
        self.assertEqual(s.world, "/ws/romeo/maps/campus.bt")
        self.assertEqual(s.actors, "/ws/romeo/config/actors.yaml")
        self.assertEqual(s.sut_launch, "/ws/romeo/launch/path_follower.launch")
        self.assertEqual(s.sut_args, {"robot": "romeo1", "safety_stop": "true", "lookahead": "2.5"})
        self.assertEqual([(v.robot_id, v.x, v.y, v.orientation_deg, v.ns) for v in s.vehicles],
                         [(1, 0.0, 0.0, 0.0, "romeo1")])
        self.assertEqual(s.path, [(0.0, 2.0), (0.0, 15.0), (5.0, 18.0)])
        self.assertEqual((s.goal.x, s.goal.y, s.goal.radius, s.goal.polygon), (5.0, 18.0, 1.5, None))
        self.assertEqual((s.time_limit, s.seeds, s.expect), (60.0, [0, 1, 2], []))
        self.assertEqual(s.criteria["stay_inside"], [(-10, -5), (10, -5), (10, 30), (-10, 30)])
        self.assertEqual((s.criteria["no_collision"], s.criteria["min_clearance"]), (True, 0.5))

    def test_defaults(self):
        s = schema.parse(GOOD.replace("world: $(find romeo)/maps/campus.bt\n", "").replace(
            "actors: $(find romeo)/config/actors.yaml\n", "").replace("seeds: 3", "seeds: [3, 7, 11]").replace(
            "expect: pass", "expect: [no_collision, max_speed]"), "p.yaml", resolve)
        self.assertEqual((s.world, s.actors, s.seeds), ("/ws/romeo/maps/campus.bt", "none", [3, 7, 11]))
        self.assertEqual(s.actor_states_rate, 20.0)
        self.assertEqual(s.expect, ["no_collision", "max_speed"])

    def test_the_briefs_example_error(self):
        self.assertEqual(problems(GOOD, "min_clearance: 0.5", "min_clearance: abc"),
                         ["pedestrian.yaml:14: criteria.min_clearance: must be a number >= 0, got 'abc'"])

    def test_unknown_keys_at_every_level(self):
        self.assertEqual(problems(GOOD, "time_limit: 60.0", "time_limit: 60.0\ntimelimit: 60"),
                         ["pedestrian.yaml:12: timelimit: unknown key (known: %s)" % ", ".join(schema.TOP_KEYS)])
        self.assertEqual(problems(GOOD, "  max_speed: 2.0", "  max_sped: 2.0"),
                         ["pedestrian.yaml:19: criteria.max_sped: unknown key (known: %s)"
                          % ", ".join(schema.CRITERIA)])
        self.assertEqual(problems(GOOD, "x: 0.0, y: 0.0,", "x: 0.0, z: 0.0,"),
                         ["pedestrian.yaml:5: vehicles[0].z: unknown key (known: robot_id, x, y, orientation_deg)"])
        self.assertEqual(problems(GOOD, "  args:", "  arg:"), [
            "pedestrian.yaml:8: system_under_test.arg: unknown key (known: launch, args)"])

    def test_missing_fields_name_the_mapping_line(self):
        self.assertEqual(problems(GOOD, "time_limit: 60.0\n", ""), ["pedestrian.yaml:1: time_limit: missing"])
        self.assertEqual(problems(GOOD, "{robot_id: 1, x", "{x"), ["pedestrian.yaml:5: vehicles[0].robot_id: missing"])
        self.assertEqual(problems(GOOD, "goal: {x: 5.0, y: 18.0, radius: 1.5}", "goal: {x: 5.0, y: 18.0}"),
                         ["pedestrian.yaml:10: goal.radius: missing (a goal is {x, y, radius} or "
                          "{polygon: [[x, y], ...]})"])

    def test_types_and_ranges(self):
        cases = [("min_clearance: 0.5", "min_clearance: -0.1", "14: criteria.min_clearance: must be a number >= 0, got '-0.1'"),
                 ("min_clearance: 0.5", "min_clearance: true", "14: criteria.min_clearance: must be a number >= 0, got 'true'"),
                 ("min_clearance: 0.5", "min_clearance: .nan", "14: criteria.min_clearance: must be a number >= 0, got '.nan'"),
                 ("reach_goal: 45.0", "reach_goal: 0", "15: criteria.reach_goal: must be a number > 0, got '0'"),
                 ("no_collision: true", "no_collision: 1", "16: criteria.no_collision: must be true or false, got '1'"),
                 ("time_limit: 60.0", "time_limit: [60]", "11: time_limit: must be a number > 0, got a list"),
                 ("seeds: 3", "seeds: 0", "12: seeds: must be an integer >= 1, got '0'"),
                 ("seeds: 3", "seeds: [1, x]", "12: seeds[1]: must be an integer >= 0, got 'x'"),
                 ("seeds: 3", "seeds: [4, 4]", "12: seeds[1]: seed 4 is given twice"),
                 ("name: pedestrian_crossing", "name: pedestrian crossing",
                  "1: name: must be letters, digits and _, got 'pedestrian crossing'"),
                 ("robot_id: 1,", "robot_id: -1,", "5: vehicles[0].robot_id: must be an integer >= 0, got '-1'"),
                 ("radius: 1.5", "radius: 0", "10: goal.radius: must be a number > 0, got '0'"),
                 ("path: [[0.0, 2.0], [0.0, 15.0], [5.0, 18.0]]", "path: [[0.0, 2.0]]",
                  "9: path: must be a list of at least 2 [x, y] points, got a list"),
                 ("[5.0, 18.0]]", "[5.0, 18.0, 1]]", "9: path[2]: must be a point [x, y], got a list"),
                 ("[[-10, -5], [10, -5], [10, 30], [-10, 30]]", "[[-10, -5], [10, -5]]",
                  "20: criteria.stay_inside: must be a list of at least 3 [x, y] points, got a list"),
                 ("expect: pass", "expect: [max_speed, no_colision]",
                  "21: expect[1]: must be one of this scenario's criteria (%s), got 'no_colision'"
                  % ", ".join(["min_clearance", "reach_goal", "no_collision", "max_cross_track_error",
                               "max_lateral_acceleration", "max_speed", "stay_inside"])),
                 ("expect: pass", "expect: fail", "21: expect: must be pass or a list of the criteria expected to "
                  "fail, got 'fail'"),
                 ("reach_goal: 45.0", "reach_goal: 61", "15: criteria.reach_goal: 61 s is beyond time_limit 60 s"),
                 ("time_limit: 60.0", "time_limit: 60.0\nactor_states_rate: -1",
                  "12: actor_states_rate: must be a number >= 0, got '-1'"),
                 ("time_limit: 60.0", "time_limit: 60.0\nactor_states_rate: 2000",
                  "12: actor_states_rate: must be at most 1000 Hz, got 2000")]
        for old, new, want in cases:
            self.assertEqual(problems(GOOD, old, new), ["pedestrian.yaml:" + want], new)

    def test_criteria_need_what_they_measure_against(self):
        self.assertEqual(problems(GOOD, "path: [[0.0, 2.0], [0.0, 15.0], [5.0, 18.0]]\n", ""),
                         ["pedestrian.yaml:16: criteria.max_cross_track_error: needs a path in the scenario"])
        self.assertEqual(problems(GOOD, "goal: {x: 5.0, y: 18.0, radius: 1.5}\n", ""),
                         ["pedestrian.yaml:14: criteria.reach_goal: needs a goal in the scenario"])

    def test_goal_is_a_circle_or_a_polygon(self):
        self.assertEqual(problems(GOOD, "goal: {x: 5.0, y: 18.0, radius: 1.5}",
                                  "goal: {x: 5.0, polygon: [[0, 0], [1, 0], [1, 1]]}"),
                         ["pedestrian.yaml:10: goal.x: a goal is a circle (x, y, radius) or a polygon, not both"])
        s = schema.parse(GOOD.replace("goal: {x: 5.0, y: 18.0, radius: 1.5}", "goal: {polygon: [[0, 0], [1, 0], [1, 1]]}"),
                         "p.yaml", resolve)
        self.assertEqual(s.goal.polygon, [(0, 0), (1, 0), (1, 1)])

    def test_vehicles(self):
        two = "  - {robot_id: 1, x: 0.0, y: 0.0, orientation_deg: 0.0}\n  - {robot_id: 1, x: 3.0}\n"
        self.assertEqual(problems(GOOD, "  - {robot_id: 1, x: 0.0, y: 0.0, orientation_deg: 0.0}\n", two),
                         ["pedestrian.yaml:6: vehicles[1].robot_id: robot_id 1 is given twice"])
        self.assertEqual(problems(GOOD, "  - {robot_id: 1, x: 0.0, y: 0.0, orientation_deg: 0.0}\n", "  []\n"),
                         ["pedestrian.yaml:5: vehicles: must be a non-empty list, got a list"])

    def test_find_of_an_unknown_package(self):
        self.assertEqual(problems(GOOD, "$(find romeo)/launch", "$(find romeo_nope)/launch"),
                         ["pedestrian.yaml:7: system_under_test.launch: $(find romeo_nope): no package romeo_nope"])

    def test_files_named_must_exist_when_loaded(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "pedestrian.yaml")
            with open(path, "w") as f:
                f.write(GOOD)
            with self.assertRaises(schema.ScenarioError) as e:
                schema.load(path, resolve)
            self.assertEqual(e.exception.problems, [
                "%s:2: world: no such file: /ws/romeo/maps/campus.bt" % path,
                "%s:3: actors: no such file: /ws/romeo/config/actors.yaml" % path,
                "%s:7: system_under_test.launch: no such file: /ws/romeo/launch/path_follower.launch" % path])
            for name in ("maps/campus.bt", "config/actors.yaml", "launch/path_follower.launch"):
                os.makedirs(os.path.dirname(os.path.join(d, name)), exist_ok=True)
                open(os.path.join(d, name), "w").close()
            self.assertEqual(schema.load(path, lambda pkg: d).world, os.path.join(d, "maps/campus.bt"))

    def test_every_problem_is_reported(self):
        got = problems(GOOD.replace("max_speed: 2.0", "max_speed: fast").replace("seeds: 3", "seeds: -2"))
        self.assertEqual(got, ["pedestrian.yaml:12: seeds: must be an integer >= 1, got '-2'",
                               "pedestrian.yaml:19: criteria.max_speed: must be a number >= 0, got 'fast'"])

    def test_yaml_syntax_error_names_the_line(self):
        got = problems(GOOD, "seeds: 3", "seeds: [3")
        self.assertEqual(len(got), 1)
        self.assertTrue(got[0].startswith("pedestrian.yaml:13: "), got)

    def test_not_a_mapping(self):
        self.assertEqual(problems("- 1\n- 2\n"), ["pedestrian.yaml:1: : must be a mapping, got a list"])
        self.assertEqual(problems(""), ["pedestrian.yaml:1: the file is empty"])


if __name__ == "__main__":
    sys.exit(unit_main.main("romeo.scenario_schema", [Schema], __doc__))
