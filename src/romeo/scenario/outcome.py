"""A seed's outcome as plain data (ROS-free): the criteria's results, where and why the run ended, the wall
time it took and a digest of its recorded track. The runner writes every seed's outcome to results.json in
the report folder; parallel jobs (jobs.py) hand theirs to the runner this way, one JSON line per seed."""
import hashlib
import json

from romeo.scenario.criteria import Result


def track_digest(track):
    """SHA-1 of the track's ground truth and collisions as repr() gives their floats: equal digests, bit-identical
    runs. What every seed records (the runner records cmd, dcx and the actors only for a picture, ros_io)."""
    h = hashlib.sha1()
    for rows in (track.gt, track.collisions):
        h.update(repr(rows).encode())
    return h.hexdigest()


def of_seed(seed, track, results, seconds):
    return {"seed": seed, "end": track.end, "end_reason": track.end_reason, "seconds": seconds,
            "track_sha1": track_digest(track),
            "criteria": [[r.name, r.passed, r.worst, r.at, r.message] for r in results]}


def results_of(outcome):
    """The outcome's [criteria.Result]."""
    return [Result(name, passed, worst, at, message) for name, passed, worst, at, message in outcome["criteria"]]


def dumps(outcome):
    return json.dumps(outcome, sort_keys=True, allow_nan=True)


def loads(line):
    return json.loads(line)


def write_all(path, outcomes):
    """results.json: {"seeds": [outcome, ...]} in seed order."""
    with open(path, "w") as f:
        json.dump({"seeds": [outcomes[s] for s in sorted(outcomes)]}, f, sort_keys=True, indent=1, allow_nan=True)
