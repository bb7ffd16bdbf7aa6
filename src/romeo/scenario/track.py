"""What the runner records of one seed's run, as plain lists (the criteria and the report read it). Times are
s of simulated time since the seed's start; positions m in map (ENU); yaw rad (REP-103); speeds m/s."""


class Track:
    """gt: [(t, x, y, yaw, speed, yaw_rate)] of ground_truth (speed: twist.linear.x, yaw_rate: twist.angular.z,
    base_link); clearance: [(t, distance)] (+Inf beyond the horizon); collisions: [(t, what, x, y, speed)] of
    the BEGIN events; cmd and dcx: [(t, speed, curvature)]; actors: {name: [(t, x, y)]}; end: the time the
    run ended and why ("goal", "collision", "time_limit")."""

    def __init__(self, seed):
        self.seed = seed
        self.gt, self.clearance, self.collisions, self.cmd, self.dcx = [], [], [], [], []
        self.actors = {}
        self.end, self.end_reason = None, None


def truth_gap(track, step):
    """The first stretch of the run without ground truth: (a, b), the times (s) of two samples (a = 0, the
    seed's start, for the first) further apart than one step of `step` s, or None. A gap means messages lost on
    the way, or a subscriber connected late: the criteria would judge part of the run as if it were all."""
    before = 0.0
    for row in track.gt:
        if row[0] - before > 1.5 * step:
            return before, row[0]
        before = row[0]
    return None
