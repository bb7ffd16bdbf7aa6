"""The scenario criteria (docs/scenarios.md), each evaluated on a recorded Track (ground truth, never what
the guidance believes): a Result with the verdict, the worst value, its time and a message naming the
criterion, the seed, the time and the value, e.g. `seed 7: max_cross_track_error 0.41 m at t=23.40 s > 0.30 m`.
A bound is met when equal (a maximum is <=, a minimum >=)."""
import math

from romeo.scenario import geometry

UNITS = {"reach_goal": "s", "no_collision": "", "min_clearance": "m", "max_cross_track_error": "m",
         "max_lateral_acceleration": "m/s^2", "max_speed": "m/s", "stay_inside": "m"}


class Result:
    """name: the criterion; passed; worst: its worst value (reach_goal: the time reached, None if not;
    no_collision: the number of collisions; stay_inside: the largest signed distance to the polygon's
    boundary, + outside); at: the time of the worst value (s since the start) or None; message."""

    def __init__(self, name, passed, worst, at, message):
        self.name, self.passed, self.worst, self.at, self.message = name, passed, worst, at, message

    def __repr__(self):
        return "Result(%s, %s, %r, %r, %r)" % (self.name, self.passed, self.worst, self.at, self.message)


def in_goal(goal, x, y):
    """True if (x, y) (m, map) is inside the goal (a schema.Goal: circle or polygon)."""
    if goal.polygon is not None:
        return geometry.inside(x, y, goal.polygon)
    return math.hypot(x - goal.x, y - goal.y) <= goal.radius


def _goal_distance(goal, x, y):
    if goal.polygon is not None:
        return max(0.0, geometry.signed_distance(x, y, goal.polygon))
    return max(0.0, math.hypot(x - goal.x, y - goal.y) - goal.radius)


def _worst(samples, key):
    """(value, t) of the sample with the largest key(sample); samples (t, ...)."""
    best = max(samples, key=key)
    return key(best), best[0]


def _bound(name, seed, value, at, limit, maximum):
    unit = UNITS[name]
    passed = value <= limit if maximum else value >= limit
    op = ("<=" if passed else ">") if maximum else (">=" if passed else "<")
    return Result(name, passed, value, at, "seed %d: %s %.2f %s at t=%.2f s %s %.2f %s"
                  % (seed, name, value, unit, at, op, limit, unit))


def reach_goal(track, limit, goal):
    for s in track.gt:
        if in_goal(goal, s[1], s[2]):
            t = s[0]
            passed = t <= limit
            return Result("reach_goal", passed, t, t, "seed %d: reach_goal at t=%.2f s %s %.2f s"
                          % (track.seed, t, "<=" if passed else ">", limit))
    d, at = min((_goal_distance(goal, s[1], s[2]), s[0]) for s in track.gt)
    end = track.end if track.end is not None else track.gt[-1][0]
    return Result("reach_goal", False, None, None,
                  "seed %d: reach_goal not reached by t=%.2f s (limit %.2f s); closest %.2f m from the goal "
                  "at t=%.2f s" % (track.seed, end, limit, d, at))


def no_collision(track, required):
    if not track.collisions:
        return Result("no_collision", True, 0, None, "seed %d: no_collision: none" % track.seed)
    t, what, x, y, speed = track.collisions[0]
    more = len(track.collisions) - 1
    return Result("no_collision", not required, len(track.collisions), t,
                  "seed %d: no_collision: hit %s at t=%.2f s at (%.2f, %.2f) m, %.2f m/s%s"
                  % (track.seed, what, t, x, y, speed, " (and %d more)" % more if more else ""))


def min_clearance(track, limit):
    if not track.clearance:
        return Result("min_clearance", False, None, None, "seed %d: min_clearance: no clearance samples"
                      % track.seed)
    value, at = _worst(track.clearance, lambda s: -s[1])
    return _bound("min_clearance", track.seed, -value, at, limit, maximum=False)


def max_cross_track_error(track, limit, path):
    value, at = _worst(track.gt, lambda s: geometry.polyline_distance(s[1], s[2], path))
    return _bound("max_cross_track_error", track.seed, value, at, limit, maximum=True)


def max_lateral_acceleration(track, limit):
    value, at = _worst(track.gt, lambda s: abs(s[4] * s[5]))
    return _bound("max_lateral_acceleration", track.seed, value, at, limit, maximum=True)


def max_speed(track, limit):
    value, at = _worst(track.gt, lambda s: abs(s[4]))
    return _bound("max_speed", track.seed, value, at, limit, maximum=True)


def stay_inside(track, polygon):
    worst = max(track.gt, key=lambda s: geometry.signed_distance(s[1], s[2], polygon))
    d = geometry.signed_distance(worst[1], worst[2], polygon)
    if d <= 0.0:
        return Result("stay_inside", True, d, worst[0], "seed %d: stay_inside: at least %.2f m inside"
                      % (track.seed, -d))
    return Result("stay_inside", False, d, worst[0], "seed %d: stay_inside %.2f m outside at t=%.2f s at "
                  "(%.2f, %.2f) m" % (track.seed, d, worst[0], worst[1], worst[2]))


def evaluate(scenario, track):
    """[Result] of every criterion of the scenario, in the order of schema.CRITERIA."""
    checks = {"reach_goal": lambda v: reach_goal(track, v, scenario.goal),
              "no_collision": lambda v: no_collision(track, v),
              "min_clearance": lambda v: min_clearance(track, v),
              "max_cross_track_error": lambda v: max_cross_track_error(track, v, scenario.path),
              "max_lateral_acceleration": lambda v: max_lateral_acceleration(track, v),
              "max_speed": lambda v: max_speed(track, v),
              "stay_inside": lambda v: stay_inside(track, v)}
    out = []
    for name in (n for n in UNITS if n in scenario.criteria):
        if not track.gt and name not in ("no_collision", "min_clearance"):
            out.append(Result(name, False, None, None, "seed %d: %s: no ground_truth samples" % (track.seed, name)))
        else:
            out.append(checks[name](scenario.criteria[name]))
    return out
