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
