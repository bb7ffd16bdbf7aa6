"""The report of a seed's run, a PNG (matplotlib, Agg): the true track over the world's obstacles in plan
with the reference path, the goal, the stay_inside polygon, the actors' tracks and the collision points;
clearance and cross-track error over time; commanded vs measured speed and curvature. Measured: the DCX's
(what the controller reports) and the ground truth's (speed twist.linear.x, curvature yaw_rate / speed)."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
from matplotlib.patches import Circle, Polygon  # noqa: E402

from romeo.scenario import geometry  # noqa: E402

MIN_SPEED_FOR_CURVATURE = 0.1  # m/s: below it yaw_rate / speed says nothing about the steering


def _column(samples, i):
    return [s[i] for s in samples]


def _plan(ax, scenario, track, obstacles):
    xs, ys = _column(track.gt, 1), _column(track.gt, 2)
    for poly, overhead in obstacles:
        ax.add_patch(Polygon(poly, closed=True, facecolor="0.85" if overhead else "0.45", edgecolor="none",
                             zorder=1))
    if scenario.criteria.get("stay_inside"):
        ax.add_patch(Polygon(scenario.criteria["stay_inside"], closed=True, fill=False, linestyle=":",
                             edgecolor="tab:purple", label="stay_inside", zorder=2))
    goal = scenario.goal
    if goal is not None:
        patch = (Polygon(goal.polygon, closed=True) if goal.polygon is not None
                 else Circle((goal.x, goal.y), goal.radius))
        patch.set(facecolor="tab:green", alpha=0.3, edgecolor="tab:green", label="goal", zorder=2)
        ax.add_patch(patch)
    if scenario.path:
        ax.plot(_column(scenario.path, 0), _column(scenario.path, 1), "--", color="tab:blue", lw=1,
                label="reference path", zorder=3)
    for name, states in sorted(track.actors.items()):
        ax.plot(_column(states, 1), _column(states, 2), color="tab:orange", lw=1, alpha=0.8, zorder=3)
        if states:
            ax.plot(states[-1][1], states[-1][2], "o", color="tab:orange", ms=4, zorder=3)
    if track.actors:
        ax.plot([], [], color="tab:orange", label="actors")
    ax.plot(xs, ys, color="k", lw=1.5, label="true track", zorder=4)
    if xs:
        ax.plot(xs[0], ys[0], "k^", ms=6, zorder=4)
    for t, what, x, y, _ in track.collisions:
        ax.plot(x, y, "rX", ms=12, zorder=5)
        ax.annotate("%s t=%.1f s" % (what, t), (x, y), xytext=(5, 5), textcoords="offset points", color="r")
    pts = [(x, y) for x, y in zip(xs, ys)] + list(scenario.path or [])
    if goal is not None:
        r = goal.radius
        pts += goal.polygon or [(goal.x - r, goal.y - r), (goal.x + r, goal.y + r)]
    if pts:
        margin = 5.0
        ax.set_xlim(min(p[0] for p in pts) - margin, max(p[0] for p in pts) + margin)
        ax.set_ylim(min(p[1] for p in pts) - margin, max(p[1] for p in pts) + margin)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m, map)")
    ax.set_ylabel("y (m, map)")
    ax.legend(loc="best", fontsize=7)


def _errors(ax, scenario, track):
    if track.clearance:
        ax.plot(_column(track.clearance, 0), [min(d, 10.0) for _, d in track.clearance], label="clearance")
    if "min_clearance" in scenario.criteria:
        ax.axhline(scenario.criteria["min_clearance"], color="tab:blue", ls=":", lw=1)
    if scenario.path:
        ax.plot(_column(track.gt, 0), [geometry.polyline_distance(s[1], s[2], scenario.path) for s in track.gt],
                label="cross-track error")
    if "max_cross_track_error" in scenario.criteria:
        ax.axhline(scenario.criteria["max_cross_track_error"], color="tab:orange", ls=":", lw=1)
    ax.set_ylabel("m")
    ax.legend(loc="best", fontsize=7)


def _speed(ax, scenario, track):
    ax.step(_column(track.cmd, 0), _column(track.cmd, 1), where="post", label="commanded")
    ax.plot(_column(track.dcx, 0), _column(track.dcx, 1), label="measured (dcx)")
    ax.plot(_column(track.gt, 0), _column(track.gt, 4), lw=0.8, label="true")
    if "max_speed" in scenario.criteria:
        ax.axhline(scenario.criteria["max_speed"], color="r", ls=":", lw=1)
    ax.set_ylabel("speed (m/s)")
    ax.legend(loc="best", fontsize=7)


def _curvature(ax, track):
    ax.step(_column(track.cmd, 0), _column(track.cmd, 2), where="post", label="commanded")
    ax.plot(_column(track.dcx, 0), _column(track.dcx, 2), label="measured (dcx)")
    true = [(s[0], s[5] / s[4]) for s in track.gt if abs(s[4]) >= MIN_SPEED_FOR_CURVATURE]
    ax.plot(_column(true, 0), _column(true, 1), lw=0.8, label="true (yaw rate / speed)")
    ax.set_ylabel("curvature (1/m)")
    ax.set_xlabel("t (s since the start)")
    ax.legend(loc="best", fontsize=7)


def write_seed(path, scenario, track, results, obstacles=()):
    """Writes the PNG of one seed's run at `path`. obstacles: [(polygon, overhead)] (world_plan)."""
    fig = plt.figure(figsize=(14, 8))
    grid = fig.add_gridspec(3, 2, width_ratios=(1.1, 1))
    _plan(fig.add_subplot(grid[:, 0]), scenario, track, obstacles)
    axes = [fig.add_subplot(grid[i, 1]) for i in range(3)]
    for ax in axes[1:]:
        ax.sharex(axes[0])
    _errors(axes[0], scenario, track)
    _speed(axes[1], scenario, track)
    _curvature(axes[2], track)
    failed = [r.message for r in results if not r.passed]
    title = "%s, seed %d: %s" % (scenario.name, track.seed, "FAIL" if failed else "pass")
    if track.end is not None:
        title += " (ended at t=%.2f s: %s)" % (track.end, track.end_reason)
    fig.suptitle(title + ("\n" + "\n".join(failed) if failed else ""), fontsize=9)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)
