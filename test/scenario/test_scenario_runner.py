#!/usr/bin/python3
"""The scenario runner's parts around a run, without a master: the command lines it starts
(romeo.scenario.processes: every argument it passes is one that launch/fleet.launch declares, for one vehicle
or several, since roslaunch refuses an unknown one only when the run starts;
the fleet file in fleet.launch's format), its command line as a user and as rostest give it, its verdict
against the expectation, and the report's table and picture. Usage: test_scenario_runner.py [--junit FILE]."""
import os
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ElementTree

import yaml

import unit_main  # noqa: F401  (puts this tree's src/ on the path)
from romeo.scenario import jobs, outcome, report, runner, schema, table, world_plan
from romeo.scenario.criteria import Result
from romeo.scenario.processes import sim_command, sut_command
from romeo.scenario.track import Track

ROOT = os.path.join(unit_main.HERE, "..", "..")
FILE = """\
name: two
world: /w/campus.bt
vehicles: [{robot_id: 3, x: 1.5, y: -2.0, orientation_deg: 90}, {robot_id: 4, x: 0, y: 12}]
system_under_test: {launch: /l/guidance.launch, args: {robot: romeo3, safety_stop: false}}
time_limit: 10
seeds: 2
criteria: {no_collision: true}
"""


def declared(launch):
    return {a.get("name") for a in ElementTree.parse(os.path.join(ROOT, "launch", launch)).getroot().iter("arg")}


def arguments(command):
    return dict(a.split(":=", 1) for a in command if ":=" in a)


class Launch(unittest.TestCase):
    def test_one_vehicle_runs_fleet_launch_with_its_pose_and_seed(self):
        # fleet_manager's worker pool, not sim.launch's stock manager: a seed about a fifth cheaper
        s = schema.parse(FILE.replace(", {robot_id: 4, x: 0, y: 12}", ""), "two.yaml")
        with tempfile.TemporaryDirectory() as logs:
            command, clock = sim_command(s, 7, 0.0, ["/guidance"], logs)
            self.assertEqual((command[:3], clock), (["roslaunch", "romeo", "fleet.launch"], "/fleet_manager/sim_clock"))
            args = arguments(command)
            self.assertEqual(set(args) - declared("fleet.launch"), set())
            self.assertEqual(args, {"fleet": os.path.join(logs, "fleet.yaml"),
                                    "use_sim_time": "true", "real_time_factor": "0", "autostart": "false",
                                    "clock_period": "0.05", "seed": "7", "world": "/w/campus.bt", "actors": "none",
                                    "participants": "[/guidance]"})
            with open(args["fleet"]) as f:  # kept with the run's logs
                self.assertEqual(yaml.safe_load(f), {"vehicles": [{"id": 3, "x": 1.5, "y": -2.0, "orientation": 90.0}]})

    def test_actors_are_published_at_the_scenarios_actor_states_rate(self):
        s = schema.parse(FILE.replace(", {robot_id: 4, x: 0, y: 12}", ""), "two.yaml")
        s.actors = "/w/actors.yaml"
        self.assertEqual(arguments(sim_command(s, 7, 0.0, [])[0])["actors_states_rate"], "20")
        s.actor_states_rate = 0.0
        self.assertEqual(arguments(sim_command(s, 7, 0.0, [])[0])["actors_states_rate"], "0")
        command, _ = sim_command(schema.parse(FILE, "two.yaml"), 0, 0.0, [])  # a fleet, no actors
        self.assertNotIn("actors_states_rate", arguments(command))
        s.vehicles.append(schema.Vehicle(4, 0.0, 12.0, 0.0))
        args = arguments(sim_command(s, 0, 0.0, [])[0])
        os.remove(args["fleet"])
        self.assertEqual(args["actors_states_rate"], "0")
        self.assertEqual(set(args) - declared("fleet.launch"), set())

    def test_jobs_that_share_the_cores_out_run_managers_of_one_worker(self):
        self.assertEqual([jobs.manager_threads(j, c) for j, c in ((1, 2), (2, 2), (3, 2), (2, 4), (2, 8), (1, 1))],
                         [2, 1, 1, 2, 2, 1])
        s = schema.parse(FILE, "two.yaml")
        command, _ = sim_command(s, 0, 0.0, [])
        self.assertNotIn("threads", arguments(command))  # fleet.launch's default
        os.remove(arguments(command)["fleet"])
        command, _ = sim_command(s, 0, 0.0, [], threads=1)
        args = arguments(command)
        os.remove(args["fleet"])
        self.assertEqual(args["threads"], "1")
        self.assertEqual(set(args) - declared("fleet.launch"), set())
        parsed = runner.parse_args(["run", "f.yaml", "--seed-list", "0", "--manager-threads", "1"])
        self.assertEqual(parsed.manager_threads, 1)

    def test_several_vehicles_run_fleet_launch_with_a_fleet_file(self):
        s = schema.parse(FILE, "two.yaml")
        command, clock = sim_command(s, 0, 10.0, [])
        self.assertEqual((command[:3], clock), (["roslaunch", "romeo", "fleet.launch"], "/fleet_manager/sim_clock"))
        args = arguments(command)
        self.assertEqual(set(args) - declared("fleet.launch"), set())
        self.assertEqual((args["participants"], args["real_time_factor"]), ("[]", "10"))
        with open(args["fleet"]) as f:
            fleet = yaml.safe_load(f)
        os.remove(args["fleet"])
        self.assertEqual(fleet, {"vehicles": [{"id": 3, "x": 1.5, "y": -2.0, "orientation": 90.0},
                                              {"id": 4, "x": 0.0, "y": 12.0, "orientation": 0.0}]})

    def test_the_system_under_test_gets_its_args(self):
        s = schema.parse(FILE, "two.yaml")
        self.assertEqual(sut_command(s), ["roslaunch", "/l/guidance.launch", "robot:=romeo3", "safety_stop:=false"])


def results(collide):
    """{seed: [Result]} of two seeds, seed 1 colliding if `collide`."""
    return {seed: [Result("reach_goal", True, 9.5, 9.5, "seed %d: reach_goal at t=9.50 s <= 10.00 s" % seed),
                   Result("no_collision", not (collide and seed == 1), 1 if collide and seed == 1 else 0, None, "m")]
            for seed in (0, 1)}


class Verdict(unittest.TestCase):
    def test_as_expected_means_every_seed(self):
        self.assertTrue(runner.verdict_ok(results(False), []))
        self.assertFalse(runner.verdict_ok(results(True), []))
        self.assertFalse(runner.verdict_ok(results(True), ["no_collision"]))  # seed 0 did not collide
        every = {s: [Result(r.name, r.name != "no_collision", r.worst, r.at, r.message) for r in rs]
                 for s, rs in results(True).items()}
        self.assertTrue(runner.verdict_ok(every, ["no_collision"]))

    def test_command_line_as_rostest_gives_it(self):
        args = runner.parse_args(["run", "p.yaml", "--seeds", "3", "--gtest_output=xml:/r/x.xml", "--text"])
        self.assertEqual((args.file, args.seeds, args.gtest_output, args.real_time_factor),
                         ("p.yaml", 3, "xml:/r/x.xml", 0.0))

    def test_expect_on_the_command_line(self):
        s = schema.parse(FILE, "two.yaml")
        self.assertEqual(runner._expected(runner.parse_args(["run", "f", "--expect", "no_collision"]), s),
                         ["no_collision"])
        self.assertEqual(runner._expected(runner.parse_args(["run", "f", "--expect", "pass"]), s), [])
        with self.assertRaises(schema.ScenarioError):
            runner._expected(runner.parse_args(["run", "f", "--expect", "max_speed"]), s)


class Report(unittest.TestCase):
    def test_table_has_a_row_per_seed_with_verdicts_and_worst_values(self):
        text = table.table(None, results(True))
        self.assertEqual(text.splitlines(), ["seed  reach_goal  no_collision", "0     pass 9.50   pass 0",
                                             "1     pass 9.50   FAIL 1"])

    def test_a_failing_seed_run_lean_is_run_again_in_full_for_its_picture(self):
        class Sim:  # what _replayed asks of ros_io.Simulation
            def __init__(self, again):
                self.again, self.feeds, self.runs = again, [], []

            def full_feed(self):
                self.feeds.append(True)

            def run_seed(self, seed, timeout, check):
                self.runs.append((seed, self.feeds[-1] if self.feeds else False))
                return self.again
        lean = Track(3)
        lean.gt = [(0.0, 1.0, 2.0, 0.5, 1.0, 0.0)]
        full = Track(3)
        full.gt, full.cmd, full.dcx = list(lean.gt), [(0.0, 1.0, 0.0)], [(0.0, 0.9, 0.0)]
        sim = Sim(full)
        self.assertIs(runner._replayed(sim, 3, lean, lambda: None), full)
        self.assertEqual(sim.runs, [(3, True)])  # the same seed, with the picture's topics
        other = Track(3)
        other.gt = [(0.0, 1.0, 2.0, 0.5, 1.0, 1e-12)]  # not the same run
        with self.assertRaisesRegex(RuntimeError, "seed 3 did not replay"):
            runner._replayed(Sim(other), 3, lean, lambda: None)

    def test_the_runner_starts_without_matplotlib(self):
        # Importing matplotlib takes some 0.4 s of every run; only a seed's picture needs it.
        import subprocess
        src = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "src")
        code = "import sys; sys.path.insert(0, %r); import romeo.scenario.runner; print('matplotlib' in sys.modules)" % src
        out = subprocess.run([sys.executable, "-c", code], stdout=subprocess.PIPE, universal_newlines=True, check=True)
        self.assertEqual(out.stdout.strip(), "False")

    def test_the_world_in_plan(self):
        scene = {"boxes": [{"center": [10, 0], "size": [4, 2, 3], "yaw": 1.5707963267948966,
                            "repeat": {"count": 2, "step": [0, 5]}},
                           {"center": [0, 0], "base": 2.6, "size": [2, 2, 0.2]}],
                 "cylinders": [{"center": [1, 1], "radius": 0.5, "height": 1}],
                 "walls": [{"start": [0, 0], "end": [0, 6], "thickness": 0.2, "height": 1}],
                 "trees": [{"position": [5, 5], "trunk_radius": 0.2, "trunk_height": 2, "crown_radius": 2}]}
        got = world_plan.scene_obstacles(scene)
        self.assertEqual([overhead for _, overhead in got], [False, False, True, False, False, True, False])

        def box(poly):
            return [round(min(p[0] for p in poly), 6), round(max(p[0] for p in poly), 6),
                    round(min(p[1] for p in poly), 6), round(max(p[1] for p in poly), 6)]
        self.assertEqual(box(got[0][0]), [9, 11, -2, 2])  # 4 m along its yaw, +Y
        self.assertEqual(box(got[1][0]), [9, 11, 3, 7])  # repeated 5 m north
        self.assertEqual(box(got[4][0]), [-0.1, 0.1, 0, 6])  # the wall, 0.2 m thick
        self.assertAlmostEqual(max(p[0] for p in got[5][0]), 7.0)  # the crown, 2 m round the trunk
        self.assertEqual(world_plan.world_obstacles("/nowhere/world.bt"), [])
        campus = world_plan.world_obstacles(os.path.join(ROOT, "maps", "campus.bt"))
        self.assertGreater(len(campus), 100)

    def test_picture_of_a_run(self):
        s = schema.parse(FILE.replace("criteria: {no_collision: true}", "criteria: {no_collision: true, "
                                      "stay_inside: [[-5, -5], [5, -5], [5, 20], [-5, 20]]}\npath: [[0, 0], [0, 10]]\n"
                                      "goal: {x: 0, y: 10, radius: 1}"), "two.yaml")
        tr = Track(3)
        tr.gt = [(k * 0.1, 0.0, k * 0.1, 1.57, 1.0, 0.0) for k in range(100)]
        tr.clearance = [(k * 0.5, 2.0) for k in range(20)]
        tr.cmd = tr.dcx = [(k * 0.5, 1.0, 0.0) for k in range(20)]
        tr.actors = {"walker": [(k * 0.1, 1.0, k * 0.05) for k in range(100)]}
        tr.collisions = [(9.9, "walker", 0.3, 9.9, 1.0)]
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "seed_3.png")
            report.write_seed(path, s, tr, results(True)[1], [([(2, 2), (3, 2), (3, 3)], False)])
            with open(path, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            self.assertGreater(os.path.getsize(path), 20000)


class Jobs(unittest.TestCase):
    def test_seeds_are_dealt_round_robin_to_the_jobs(self):
        self.assertEqual(jobs.split([4, 5, 6, 7, 8], 2), [[4, 6, 8], [5, 7]])
        self.assertEqual(jobs.split([1, 2], 3), [[1], [2]])  # no empty job

    def test_a_job_runs_the_runner_on_its_seeds_with_the_options_given(self):
        args = runner.parse_args(["run", "f.yaml", "--jobs", "2", "--expect", "no_collision", "--all-reports"])
        cmd = jobs.worker_command("/a/f.yaml", [1, 3], "/r/o.jsonl", "/r/logs", runner._passthrough(args, "/r"))
        i = cmd.index("run")
        self.assertEqual(cmd[i:i + 8], ["run", "/a/f.yaml", "--seed-list", "1,3", "--outcomes", "/r/o.jsonl", "--logs",
                                        "/r/logs"])
        self.assertIn("--all-reports", cmd)
        self.assertEqual(cmd[cmd.index("--expect") + 1], "no_collision")
        self.assertEqual(cmd[cmd.index("--report") + 1], "/r")
        self.assertNotIn("--run-on-after-goal", cmd)
        args = runner.parse_args(["run", "f.yaml", "--jobs", "2", "--run-on-after-goal", "--run-on-after-collision"])
        cmd = jobs.worker_command("/a/f.yaml", [0], "/r/o.jsonl", "/r/logs", runner._passthrough(args, "/r"))
        self.assertIn("--run-on-after-goal", cmd)
        self.assertIn("--run-on-after-collision", cmd)

    def test_an_outcome_goes_through_its_json_line_unchanged(self):
        tr = Track(7)
        tr.gt = [(0.0, 1.0, 2.0, 0.5, 1.0, 0.0), (0.01, 1.01, 2.0, 0.5, 1.0, 0.1)]
        tr.end, tr.end_reason = 0.01, "goal"
        rs = [Result("min_clearance", False, float("inf"), None, "m"), Result("reach_goal", True, 0.01, 0.01, "ok")]
        back = outcome.loads(outcome.dumps(outcome.of_seed(7, tr, rs, 1.5)))
        self.assertEqual([vars(r) for r in outcome.results_of(back)], [vars(r) for r in rs])
        self.assertEqual((back["seed"], back["end"], back["end_reason"], back["seconds"]), (7, 0.01, "goal", 1.5))
        self.assertEqual(back["track_sha1"], outcome.track_digest(tr))
        tr.gt[1] = (0.01, 1.01, 2.0, 0.5, 1.0, 0.1 + 1e-15)  # one bit: another digest
        self.assertNotEqual(back["track_sha1"], outcome.track_digest(tr))


if __name__ == "__main__":
    sys.exit(unit_main.main("romeo.scenario_runner", [Launch, Verdict, Report, Jobs], __doc__))
