#!/usr/bin/python3
"""The command lines the scenario runner starts (romeo.scenario.processes), without a master: every argument
it passes is one that launch/sim.launch (one vehicle) or launch/fleet.launch (several) declares (roslaunch
refuses an unknown one only when the run starts), with the scenario's values; the fleet file it writes is
fleet.launch's format. Usage: test_scenario_launch.py [--junit FILE]."""
import os
import sys
import unittest
import xml.etree.ElementTree as ElementTree

import yaml

import unit_main  # noqa: F401  (puts this tree's src/ on the path)
from romeo.scenario import schema
from romeo.scenario.processes import sim_command, sut_command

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
    def test_one_vehicle_runs_sim_launch_with_its_pose_and_seed(self):
        s = schema.parse(FILE.replace(", {robot_id: 4, x: 0, y: 12}", ""), "two.yaml")
        command, clock = sim_command(s, 7, 0.0, ["/guidance"])
        self.assertEqual((command[:3], clock), (["roslaunch", "romeo", "sim.launch"], "/sim_clock"))
        args = arguments(command)
        self.assertEqual(set(args) - declared("sim.launch"), set())
        self.assertEqual(args, {"robot_id": "3", "x": "1.5", "y": "-2.0", "orientation_deg": "90.0",
                                "use_sim_time": "true", "real_time_factor": "0", "autostart": "false",
                                "seed": "7", "world": "/w/campus.bt", "actors": "none",
                                "participants": "[/guidance]"})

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


if __name__ == "__main__":
    sys.exit(unit_main.main("romeo.scenario_launch", [Launch], __doc__))
