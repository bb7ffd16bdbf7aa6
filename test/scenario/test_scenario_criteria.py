#!/usr/bin/python3
"""The scenario criteria (romeo.scenario.criteria) and the recorder that cuts a run into seeds
(romeo.scenario.recorder), without a master, on constructed tracks: each criterion passes a track that keeps
it and fails one that breaks it, with a message naming the criterion, the seed, the time and the value.
Usage: test_scenario_criteria.py [--junit FILE]."""
import math
import sys
import unittest

import unit_main  # noqa: F401  (puts this tree's src/ on the path)
from romeo.scenario import criteria, schema
from romeo.scenario.recorder import Recorder
from romeo.scenario.track import truth_gap
from romeo.scenario.track import Track

SCENARIO = """\
name: t
vehicles: [{robot_id: 1}]
system_under_test: {launch: x.launch}
path: [[0, 0], [0, 10], [10, 10]]
goal: {x: 10, y: 10, radius: 1}
time_limit: 30
seeds: 1
criteria:
  reach_goal: 20
  no_collision: true
  min_clearance: 0.5
  max_cross_track_error: 0.3
  max_lateral_acceleration: 2.0
  max_speed: 2.0
  stay_inside: [[-2, -2], [2, -2], [2, 8], [12, 8], [12, 12], [-2, 12]]
"""


def along(seed=7, speed=1.0, offset=lambda t: 0.0, yaw_rate=lambda t: 0.0, until=20.0):
    """A track driving up the path's first leg (x = offset(t), y = speed * t) at 100 Hz."""
    tr = Track(seed)
    for k in range(int(round(until * 100)) + 1):
        t = k / 100.0
        tr.gt.append((t, offset(t), speed * t, math.pi / 2, speed, yaw_rate(t)))
    return tr


def scenario(**criteria_values):
    s = schema.parse(SCENARIO, "t.yaml")
    if criteria_values:
        s.criteria = criteria_values
    return s


class Criteria(unittest.TestCase):
    def test_cross_track_error(self):
        s = scenario()
        ok = criteria.max_cross_track_error(along(offset=lambda t: 0.1, until=9.0), 0.3, s.path)
        self.assertTrue(ok.passed)
        self.assertAlmostEqual(ok.worst, 0.1)
        bad = criteria.max_cross_track_error(along(offset=lambda t: 0.41 if abs(t - 2.34) < 1e-9 else 0.1, until=9.0), 0.3,
                                             s.path)
        self.assertFalse(bad.passed)
        self.assertEqual((round(bad.worst, 6), bad.at), (0.41, 2.34))
        self.assertEqual(bad.message, "seed 7: max_cross_track_error 0.41 m at t=2.34 s > 0.30 m")

    def test_cross_track_error_is_to_the_segments_not_their_lines(self):
        # beyond the end of the first leg and left of the second leg's line: 0.5 m from the corner (0, 10)
        tr = along(until=0.0)
        tr.gt.append((1.0, -0.3, 10.4, 0.0, 1.0, 0.0))
        r = criteria.max_cross_track_error(tr, 0.3, scenario().path)
        self.assertAlmostEqual(r.worst, 0.5)
        self.assertFalse(r.passed)
        tr.gt[-1] = (1.0, 5.0, 10.2, 0.0, 1.0, 0.0)  # on the second leg's side: 0.2 m
        self.assertAlmostEqual(criteria.max_cross_track_error(tr, 0.3, scenario().path).worst, 0.2)

    def test_stay_inside_a_concave_polygon(self):
        poly = scenario().criteria["stay_inside"]
        ok = criteria.stay_inside(along(offset=lambda t: 1.0, until=10.0), poly)
        self.assertTrue(ok.passed)
        self.assertAlmostEqual(ok.worst, -1.0)
        tr = along(until=0.0)
        tr.gt.append((3.5, 6.0, 7.2, 0.0, 1.0, 0.0))  # in the bounding box, in the notch: 0.8 m outside
        bad = criteria.stay_inside(tr, poly)
        self.assertFalse(bad.passed)
        self.assertAlmostEqual(bad.worst, 0.8)
        self.assertEqual(bad.message, "seed 7: stay_inside 0.80 m outside at t=3.50 s at (6.00, 7.20) m")

    def test_reach_goal_first_time_inside(self):
        goal = scenario().goal
        tr = along(until=0.0)
        for k in range(1, 200):  # east along y = 10 at 1 m/s from x = 0: inside the 1 m circle at x = 9
            tr.gt.append((k * 0.1, k * 0.1, 10.0, 0.0, 1.0, 0.0))
        ok = criteria.reach_goal(tr, 20.0, goal)
        self.assertTrue(ok.passed)
        self.assertAlmostEqual(ok.worst, 9.0)
        self.assertEqual(ok.message, "seed 7: reach_goal at t=9.00 s <= 20.00 s")
        late = criteria.reach_goal(tr, 8.5, goal)
        self.assertFalse(late.passed)
        self.assertEqual(late.message, "seed 7: reach_goal at t=9.00 s > 8.50 s")
        never = along(seed=3, until=12.0)  # up the first leg to (0, 12): 10 m from the goal's centre at y = 10
        never.end = 12.0
        bad = criteria.reach_goal(never, 20.0, goal)
        self.assertFalse(bad.passed)
        self.assertIsNone(bad.worst)
        self.assertEqual(bad.message, "seed 3: reach_goal not reached by t=12.00 s (limit 20.00 s); closest "
                                      "9.00 m from the goal at t=10.00 s")

    def test_reach_goal_polygon(self):
        goal = schema.Goal(polygon=[(-1, 5), (1, 5), (1, 6), (-1, 6)])
        r = criteria.reach_goal(along(until=10.0), 20.0, goal)
        self.assertEqual((r.passed, r.worst), (True, 5.0))

    def test_no_collision(self):
        tr = along(seed=4)
        self.assertTrue(criteria.no_collision(tr, True).passed)
        tr.collisions += [(12.3, "walker_plaza", 0.1, 12.3, 1.05), (12.9, "world", 0.2, 12.9, 0.2)]
        bad = criteria.no_collision(tr, True)
        self.assertEqual((bad.passed, bad.worst, bad.at), (False, 2, 12.3))
        self.assertEqual(bad.message, "seed 4: no_collision: hit walker_plaza at t=12.30 s at (0.10, 12.30) m, "
                                      "1.05 m/s (and 1 more)")
        self.assertTrue(criteria.no_collision(tr, False).passed)

    def test_min_clearance(self):
        tr = along(seed=2)
        tr.clearance = [(k * 0.05, math.inf if k < 10 else 2.0 - 0.01 * k) for k in range(100)]
        ok = criteria.min_clearance(tr, 0.5)
        self.assertEqual((ok.passed, round(ok.worst, 6), round(ok.at, 6)), (True, 1.01, 4.95))
        tr.clearance[60] = (3.0, 0.31)
        bad = criteria.min_clearance(tr, 0.5)
        self.assertFalse(bad.passed)
        self.assertEqual(bad.message, "seed 2: min_clearance 0.31 m at t=3.00 s < 0.50 m")
        self.assertFalse(criteria.min_clearance(Track(2), 0.5).passed)  # nothing measured is no pass

    def test_max_lateral_acceleration_is_speed_times_yaw_rate(self):
        ok = criteria.max_lateral_acceleration(along(speed=2.0, yaw_rate=lambda t: 0.9), 2.0)
        self.assertEqual((ok.passed, ok.worst), (True, 1.8))
        bad = criteria.max_lateral_acceleration(
            along(speed=2.0, yaw_rate=lambda t: -1.25 if abs(t - 5.5) < 1e-9 else 0.1), 2.0)
        self.assertFalse(bad.passed)
        self.assertEqual(bad.message, "seed 7: max_lateral_acceleration 2.50 m/s^2 at t=5.50 s > 2.00 m/s^2")

    def test_max_speed_counts_reverse(self):
        self.assertTrue(criteria.max_speed(along(speed=2.0), 2.0).passed)  # the bound itself is kept
        tr = along(speed=1.0)
        tr.gt[400] = tr.gt[400][:4] + (-2.5, 0.0)
        bad = criteria.max_speed(tr, 2.0)
        self.assertFalse(bad.passed)
        self.assertEqual(bad.message, "seed 7: max_speed 2.50 m/s at t=4.00 s > 2.00 m/s")

    def test_evaluate_every_criterion_in_order(self):
        s = scenario()
        names = [r.name for r in criteria.evaluate(s, along())]
        self.assertEqual(names, list(schema.CRITERIA))
        empty = criteria.evaluate(s, Track(9))
        self.assertFalse(any(r.passed for r in empty if r.name != "no_collision"))
        self.assertIn("seed 9: max_speed: no ground_truth samples", [r.message for r in empty])


class Recording(unittest.TestCase):
    def feed(self, rec, start, until, step=0.01, seq=0):
        for k in range(int(round(until / step)) + 1):
            rec.ground_truth(start + k * step, 0.0, k * step, math.pi / 2, 1.0, 0.0, seq + k)

    def seed(self, rec, seed, start):
        rec.begin(seed)
        rec.start(start)

    def test_a_seed_ends_at_the_goal_or_the_time_limit(self):
        s = scenario()
        rec = Recorder(s, stop_at_collision=True)
        self.seed(rec, 0, 100.0)
        self.feed(rec, 100.0, 40.0)
        tr = rec.finish()
        self.assertEqual((tr.end_reason, round(tr.end, 6), len(tr.gt)), ("time_limit", 30.0, 3001))
        s.goal = schema.Goal(x=0.0, y=5.0, radius=1.0)
        self.seed(rec, 1, 100.0)
        self.feed(rec, 100.0, 40.0)
        tr = rec.finish()
        self.assertEqual((tr.end_reason, round(tr.end, 6), tr.seed), ("goal", 4.0, 1))
        self.assertTrue(rec.ended.is_set())

    def test_the_goal_ends_a_seed_unless_asked_to_run_on(self):
        s = scenario()
        s.goal = schema.Goal(x=0.0, y=5.0, radius=1.0)
        rec = Recorder(s, stop_at_collision=True, stop_at_goal=False)
        self.seed(rec, 0, 100.0)
        self.feed(rec, 100.0, 40.0)
        self.assertTrue(rec.ended.is_set())  # at the time limit
        tr = rec.finish()
        self.assertEqual((tr.end_reason, round(tr.end, 6), len(tr.gt)), ("time_limit", 30.0, 3001))
        r = criteria.reach_goal(tr, 10.0, s.goal)
        self.assertTrue(r.passed)
        self.assertAlmostEqual(r.worst, 4.0, places=6)  # the first time inside, not the end

    def test_a_collision_ends_a_seed_when_asked(self):
        for stop in (True, False):
            rec = Recorder(scenario(), stop_at_collision=stop)
            self.seed(rec, 0, 0.0)
            self.feed(rec, 0.0, 3.0)
            rec.collision(2.5, "world", 0.0, 2.5, 1.0)
            self.assertEqual(rec.ended.is_set(), stop)
            tr = rec.finish()
            self.assertEqual((tr.end_reason, tr.end, len(tr.gt)), ("collision", 2.5, 251) if stop else ("stopped", 3.0, 301))

    def test_a_gap_in_the_ground_truth_is_found(self):
        rec = Recorder(scenario(), stop_at_collision=True)
        self.seed(rec, 0, 1.0)
        self.feed(rec, 1.01, 2.0)
        self.assertIsNone(truth_gap(rec.finish(), 0.01))
        self.seed(rec, 1, 1.0)
        self.feed(rec, 57.31, 2.0)  # a subscriber connected 56 s of simulated time late
        self.assertEqual([round(t, 6) for t in truth_gap(rec.finish(), 0.01)], [0.0, 56.31])
        self.seed(rec, 2, 1.0)
        self.feed(rec, 1.01, 1.0)
        self.feed(rec, 2.07, 1.0, seq=200)  # a batch lost on the way: 2.02 .. 2.06
        self.assertEqual([round(t, 6) for t in truth_gap(rec.finish(), 0.01)], [1.01, 1.07])

    def test_batches_numbered_by_their_first_sample(self):
        # ground_truth_batch (ros_io): a batch's header.seq goes with its first sample, the others have none
        rec = Recorder(scenario(), stop_at_collision=True)

        def batch(t0, seq):  # the five steps after t0
            for i in range(5):
                rec.ground_truth(t0 + 0.01 * (i + 1), 0.0, t0, 0.0, 1.0, 0.0, seq if i == 0 else None)
        self.seed(rec, 0, 1.0)
        for k in range(10):
            batch(1.0 + 0.05 * k, k)
        self.assertEqual(len(rec.finish().gt), 50)
        self.seed(rec, 1, 1.0)
        batch(1.5, 10)  # the old run's last batch, still on its way after the reset: not the seed's
        for k in range(4):
            batch(1.0 + 0.05 * k, 11 + k)
        tr = rec.finish()
        self.assertEqual((len(tr.gt), round(tr.gt[0][0], 9), round(tr.gt[-1][0], 9)), (20, 0.01, 0.2))

    def test_ground_truth_up_to_the_end_counts_whichever_link_came_first(self):
        rec = Recorder(scenario(), stop_at_collision=True)
        self.seed(rec, 0, 0.0)
        self.feed(rec, 0.0, 2.0)
        rec.collision(2.05, "world", 0.0, 2.05, 1.0)  # its link was faster than ground_truth's
        for k in range(1, 10):
            rec.ground_truth(2.0 + 0.01 * k, 0.0, 2.0 + 0.01 * k, 0.0, 1.0, 0.0, 200 + k)  # 2.01 .. 2.05 count
        tr = rec.finish()
        self.assertEqual((tr.end, tr.end_reason, len(tr.gt), tr.gt[-1][0]), (2.05, "collision", 206, 2.05))

    def test_messages_of_the_seed_before_are_left_out(self):
        rec = Recorder(scenario(), stop_at_collision=False)
        self.seed(rec, 0, 0.0)
        self.feed(rec, 0.0, 5.0)
        rec.clearance(4.90, 0.3, 98)
        rec.command(4.85, 1.0, 0.0, 97)
        self.assertEqual(rec.finish().clearance, [(4.90, 0.3)])
        rec.begin(1)
        rec.clearance(4.95, 0.1, 99)  # late, of seed 0, before the reset answered
        rec.start(0.0)  # time restarts at 0, the numbers too
        rec.command(4.90, 9.0, 0.0, 98)  # late, of seed 0
        rec.clearance(0.0, 2.0, 0)  # seed 1's first
        rec.command(0.05, 1.0, 0.1, 0)
        rec.command(5.5, 1.0, 0.1, 1)  # seed 1's, later than anything of seed 0
        self.feed(rec, 0.0, 1.0)
        rec.clearance(1.05, 1.5, 1)  # ahead of ground_truth
        tr = rec.finish()
        self.assertEqual(tr.clearance, [(0.0, 2.0), (1.05, 1.5)])
        self.assertEqual((tr.cmd, len(tr.gt)), ([(0.05, 1.0, 0.1), (5.5, 1.0, 0.1)], 101))

    def test_the_first_seed_takes_what_follows_the_start(self):
        for fresh, want in ((True, 3), (False, 0)):
            rec = Recorder(scenario(), stop_at_collision=False)
            rec.actors(1.0, [("walker", 0.0, 0.0)], 0)  # at the start time, before the first seed
            rec.begin(0, fresh=fresh)
            rec.start(1.0)
            for k in range(1, 4):
                rec.actors(1.0 + 0.01 * k, [("walker", 0.0, 0.01 * k)], k)
            self.assertEqual(len(rec.finish().actors.get("walker", [])), want)

    def test_the_launchs_own_start_is_superseded_by_the_reset(self):
        # The first seed of a launch: what the guidance answered at the launch's start arrives after begin(),
        # then the reset's run starts at the same time: the seed is the reset's run, as after any other seed.
        rec = Recorder(scenario(), stop_at_collision=False)
        rec.begin(0, fresh=True)
        rec.command(1.0, 0.0, 0.0, 0)
        rec.start(1.0)
        rec.command(1.0, 0.0, 0.0, 1)
        rec.command(1.05, 0.5, 0.0, 2)
        self.assertEqual([(round(t, 9), v, c) for t, v, c in rec.finish().cmd], [(0.0, 0.0, 0.0), (0.05, 0.5, 0.0)])

    def test_a_seed_shorter_than_a_period_is_told_by_the_numbers(self):
        rec = Recorder(scenario(), stop_at_collision=False)
        self.seed(rec, 0, 1.0)
        self.feed(rec, 1.0, 0.03)  # ground_truth 1.00 .. 1.03, seq 0 .. 3
        rec.clearance(1.0, 5.0, 0)
        rec.finish()
        self.seed(rec, 1, 1.0)
        rec.clearance(1.05, 4.0, 0)  # later than anything of seed 0, but numbered from the start again
        self.feed(rec, 1.0, 1.0)
        tr = rec.finish()
        self.assertEqual((tr.clearance, len(tr.gt)), ([(1.05 - 1.0, 4.0)], 101))

    def test_a_collision_later_than_the_seed_befores_counts(self):
        rec = Recorder(scenario(), stop_at_collision=False)
        self.seed(rec, 0, 0.0)
        self.feed(rec, 0.0, 8.0)
        rec.collision(7.4, "world", 0.0, 7.4, 1.0, 0)
        rec.finish()
        self.seed(rec, 1, 0.0)
        self.feed(rec, 0.0, 9.5)
        rec.collision(9.0, "walker", 0.0, 9.0, 1.0, 1)  # a numbering that runs on over resets
        self.assertEqual([c[1] for c in rec.finish().collisions], ["walker"])

    def test_a_reset_that_numbers_on_is_told_by_the_stamps(self):
        rec = Recorder(scenario(), stop_at_collision=False)
        self.seed(rec, 0, 1.0)
        self.feed(rec, 1.0, 2.0)
        rec.finish()
        self.seed(rec, 1, 1.0)
        self.feed(rec, 1.0, 1.0, seq=500)
        self.assertEqual(len(rec.finish().gt), 101)


if __name__ == "__main__":
    sys.exit(unit_main.main("romeo.scenario_criteria", [Criteria, Recording], __doc__))
