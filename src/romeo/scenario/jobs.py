"""`scenario run --jobs N` (docs/scenarios.md): the seeds split over N simulators. Each job is a runner of its
own (a worker) against a roscore of its own on a free port: its simulator and system under test started once,
its seeds one after another through reset, as one runner does; it hands each seed's outcome back as a JSON
line (outcome.py). A seed's outcome does not depend on the job that ran it nor on the seed before it (a reset
replays a fresh launch with the seed), so the table, JUnit and report are the ones a single runner makes.
One closed loop leaves a core idle part of the time (the round trips between simulator and guidance); two
use it. No rospy here: the workers are processes."""
import os
import socket
import subprocess
import sys
import time

from romeo.scenario import outcome
from romeo.scenario.processes import stop_group

STOP_WAIT = 20.0  # s a worker has to stop on SIGINT before SIGKILL


def split(seeds, n):
    """The seeds dealt round-robin to n jobs (none empty)."""
    return [seeds[i::n] for i in range(n) if seeds[i::n]]


def free_port():
    """A TCP port free on localhost now (the worker's roscore takes it)."""
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def manager_threads(jobs, cores):
    """The worker threads of each job's nodelet manager: fleet.launch's two, fewer when the jobs would share the
    cores out (two jobs on two cores: one each). Each job is one closed loop that waits on its guidance most of
    the time; with the cores all taken, a second worker only adds thread switches (docs/performance.md)."""
    return max(1, min(2, cores // max(1, jobs)))


def worker_command(file, seeds, outcomes, logs, passthrough):
    return [sys.executable, "-c", "import sys; from romeo.scenario.runner import main; sys.exit(main(sys.argv))",
            "run", file, "--seed-list", ",".join(str(s) for s in seeds), "--outcomes", outcomes,
            "--logs", logs] + passthrough


class Jobs:
    """The workers, started by start(), stopped by stop() (also when the run fails)."""

    def __init__(self, file, seed_sets, logs_dir, passthrough):
        self._jobs = []
        for i, seeds in enumerate(seed_sets):
            logs = os.path.join(logs_dir, "job_%d" % i)
            os.makedirs(logs, exist_ok=True)
            self._jobs.append({"seeds": seeds, "logs": logs, "outcomes": os.path.join(logs, "outcomes.jsonl"),
                               "offset": 0, "proc": None, "log": None, "file": file, "pass": passthrough})

    def start(self):
        for j in self._jobs:
            open(j["outcomes"], "w").close()
            j["log"] = open(os.path.join(j["logs"], "runner.log"), "w")
            env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % free_port())
            j["proc"] = subprocess.Popen(worker_command(j["file"], j["seeds"], j["outcomes"], j["logs"], j["pass"]),
                                         stdout=j["log"], stderr=subprocess.STDOUT, env=env, start_new_session=True)

    def _new_outcomes(self, j):
        with open(j["outcomes"]) as f:
            f.seek(j["offset"])
            text = f.read()
        done = text[:text.rfind("\n") + 1]  # whole lines only: the worker may be writing the next
        j["offset"] += len(done)
        return [outcome.loads(line) for line in done.splitlines() if line.strip()]

    def follow(self, on_outcome, poll=0.1):
        """Calls on_outcome(outcome) for each seed as its job finishes it, until every worker has exited.
        Returns None, or what stopped a job (a worker that could not run, exit status 2: its log's last line)."""
        while True:
            running = False
            for j in self._jobs:
                exited = j["proc"].poll() is not None  # before reading: then nothing is left unread
                for o in self._new_outcomes(j):
                    on_outcome(o)
                running = running or not exited
            if not running:
                break
            time.sleep(poll)
        errors = []
        for i, j in enumerate(self._jobs):
            if j["proc"].returncode not in (0, 1):
                j["log"].flush()
                with open(os.path.join(j["logs"], "runner.log"), errors="replace") as f:
                    lines = [line.strip() for line in f if line.strip()]
                errors.append("job %d (seeds %s) exited %d: %s (log: %s)" % (
                    i, ",".join(map(str, j["seeds"])), j["proc"].returncode, lines[-1] if lines else "no output",
                    os.path.join(j["logs"], "runner.log")))
        return "; ".join(errors) or None

    def stop(self):
        for j in self._jobs:
            if j["proc"] is not None:
                stop_group(j["proc"], STOP_WAIT)
            if j["log"]:
                j["log"].close()
