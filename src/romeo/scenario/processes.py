"""The processes a scenario run starts (ROS layer, no rospy): a roscore if no master runs, the simulator
(fleet.launch, for one vehicle too) and the system under test, each a roslaunch in a
process group of its own, stopped with SIGINT (roslaunch's own shutdown), SIGKILL after a bounded wait."""
import os
import signal
import subprocess
import tempfile
import time

import rosgraph
import yaml

STOP_WAIT = 15.0  # s of wall time a roslaunch gets to stop its nodes after SIGINT


def stop_groups(ps, wait):
    """Stops processes ps and their process groups together: SIGINT to each (roslaunch's and the runner's own
    shutdown), SIGKILL to those still running after wait s of wall time (one wait for all, not one each)."""
    live = [p for p in ps if p.poll() is None]
    for p in live:
        os.killpg(p.pid, signal.SIGINT)
    deadline = time.monotonic() + wait
    for p in live:
        try:
            p.wait(max(0.0, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()


def stop_group(p, wait):
    stop_groups([p], wait)


def sim_command(scenario, seed, real_time_factor, participants, directory=None, threads=None):
    """The roslaunch command line of the simulator, and the namespace of its clock's services. The fleet file
    it launches is written to directory/fleet.yaml (the run's logs, kept with them), or to a temporary file.
    threads: the manager's worker threads (None: fleet.launch's default)."""
    # /clock every control period, not every step: every node of the graph that keeps ROS time hears it (the
    # guidance, sim_clock's loader), and the lockstep does not need it (docs/performance.md).
    common = ["use_sim_time:=true", "real_time_factor:=%g" % real_time_factor, "autostart:=false", "clock_period:=0.05",
              "seed:=%d" % seed, "world:=%s" % scenario.world, "actors:=%s" % scenario.actors,
              "participants:=%s" % yaml.safe_dump(participants, default_flow_style=True).strip()]
    if scenario.actors != "none":
        common.append("actors_states_rate:=%g" % scenario.actor_states_rate)
    if threads is not None:
        common.append("threads:=%d" % threads)
    # One vehicle too: fleet_manager runs its nodelets on romeo's worker pool, where sim.launch's stock
    # nodelet manager hands every callback from its dispatch thread to a worker; the same streams bit for
    # bit, a seed about a fifth cheaper (docs/performance.md#scenarios-seeds-through-reset).
    fleet = {"vehicles": [{"id": v.robot_id, "x": v.x, "y": v.y, "orientation": v.orientation_deg}
                          for v in scenario.vehicles]}
    if directory is None:
        fd, path = tempfile.mkstemp(prefix="scenario_%s_" % scenario.name, suffix="_fleet.yaml")
        f = os.fdopen(fd, "w")
    else:
        path = os.path.join(directory, "fleet.yaml")
        f = open(path, "w")
    with f:
        yaml.safe_dump(fleet, f)
    return ["roslaunch", "romeo", "fleet.launch", "fleet:=%s" % path] + common, "/fleet_manager/sim_clock"


def sut_command(scenario):
    return ["roslaunch", scenario.sut_launch] + ["%s:=%s" % kv for kv in sorted(scenario.sut_args.items())]


class SutNodes:
    """The node names the system under test's launch file starts (roslaunch --nodes): its participants. Asked
    at construction, in a process of its own (it needs no master), answered by get(): the runner starts the
    master meanwhile."""

    def __init__(self, scenario):
        self._launch = scenario.sut_launch
        self._p = subprocess.Popen(["roslaunch", "--nodes"] + sut_command(scenario)[1:], stdout=subprocess.PIPE,
                                   stderr=subprocess.PIPE, universal_newlines=True)

    def get(self, timeout=60.0):
        try:
            out, err = self._p.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            self._p.kill()
            self._p.communicate()
            raise RuntimeError("roslaunch --nodes %s: no answer within %.0f s" % (self._launch, timeout))
        if self._p.returncode != 0:
            raise RuntimeError("roslaunch --nodes %s: %s" % (self._launch, err.strip()))
        return [line.strip() for line in out.splitlines() if line.strip().startswith("/")]

    def cancel(self):
        if self._p.poll() is None:
            self._p.kill()
            self._p.communicate()


class Processes:
    """The started processes, stopped in reverse order by stop() (also when the run fails)."""

    def __init__(self, log_dir):
        self._started, self.log_dir = [], log_dir
        os.makedirs(log_dir, exist_ok=True)

    def start(self, name, command):
        log = open(os.path.join(self.log_dir, name + ".log"), "w")
        p = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        self._started.append((name, p, log))
        return p

    def ensure_master(self, timeout=30.0):
        """Starts a roscore if no master answers at ROS_MASTER_URI (a rostest has one: it is used)."""
        if rosgraph.is_master_online():
            return False
        port = rosgraph.network.parse_http_host_and_port(rosgraph.get_master_uri())[1]
        self.start("roscore", ["roscore", "-p", str(port)])
        self.wait(lambda: rosgraph.is_master_online(), timeout, "the roscore (port %d) to answer" % port)
        return True

    def wait(self, ready, timeout, what):
        """Polls ready() until true; raises RuntimeError after timeout s of wall time or if a process died."""
        deadline = time.monotonic() + timeout
        while not ready():
            self.check(what)
            if time.monotonic() > deadline:
                raise RuntimeError("no %s within %.0f s" % (what, timeout))
            time.sleep(0.05)

    def check(self, what):
        """Raises RuntimeError naming a started process that exited (and its log)."""
        for name, p, _ in self._started:
            if p.poll() is not None:
                raise RuntimeError("%s exited (%d) while waiting for %s; see %s" % (
                    name, p.returncode, what, os.path.join(self.log_dir, name + ".log")))

    def stop(self):
        """Stops the launches together, then the roscore if it started one (their nodes unregister from it)."""
        master = [p for name, p, _ in self._started if name == "roscore"]
        stop_groups([p for name, p, _ in self._started if name != "roscore"], STOP_WAIT)
        stop_groups(master, STOP_WAIT)
        for _, _, log in self._started:
            log.close()
        self._started = []
