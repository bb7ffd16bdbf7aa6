"""The seed x criterion table of a run as text (what the runner prints and writes to table.txt): pass or FAIL
and each criterion's worst value. Apart from report.py, which draws with matplotlib: importing that takes some
0.4 s, and a run whose seeds all pass draws nothing."""
import math


def table(scenario, results_by_seed):
    """The seed x criterion table as text: pass/FAIL and each criterion's worst value."""
    names = [n for n in _criteria_order(results_by_seed)]
    rows = [["seed"] + names]
    for seed in sorted(results_by_seed):
        by_name = {r.name: r for r in results_by_seed[seed]}
        row = [str(seed)]
        for n in names:
            r = by_name.get(n)
            row.append("-" if r is None else "%s %s" % ("pass" if r.passed else "FAIL", _value(r)))
        rows.append(row)
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    return "\n".join("  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip() for r in rows)


def _criteria_order(results_by_seed):
    seen = []
    for results in results_by_seed.values():
        for r in results:
            if r.name not in seen:
                seen.append(r.name)
    return seen


def _value(r):
    if r.worst is None:
        return "-"
    if r.name == "no_collision":
        return "%d" % r.worst
    return "inf" if math.isinf(r.worst) else "%.2f" % r.worst
