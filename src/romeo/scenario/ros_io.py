"""The runner's link to a running simulation (rospy): the vehicle under test's topics into a Recorder, the
reference path published latched, and the run-time control services of the clock (docs/topics.md,
"Run-time control"): start, reset (with the seed), resume, and step 0 to hold and learn the time held at."""
import math
import time

import rosgraph
import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Path
from std_srvs.srv import Empty, Trigger

from romeo.msg import ActorStates, Clearance, Collision, DcxState, DriveCommand, TruthBatch
from romeo.scenario.track import truth_gap
from romeo.srv import StepSimulation

HOLD_TIMEOUT = 30.0  # s of wall time for the last messages before a hold to arrive, and for a hold to begin
START_TIMEOUT = 120.0  # s of wall time for the first hold: time starts once the participants have joined
TOLERANCE = 1e-6  # s: stamps compared as the clock computes them (to the nanosecond)


def subscribe(*args, **kwargs):
    """A subscriber without Nagle's algorithm: the last message of a seed, written behind an unacknowledged
    one, would otherwise wait for the receiver's delayed ACK (the end-of-seed hold waited 45-59 ms)."""
    return rospy.Subscriber(*args, tcp_nodelay=True, **kwargs)


def _reset_type():
    try:
        from romeo.srv import ResetSimulation
    except ImportError:
        raise RuntimeError("this romeo has no romeo/ResetSimulation service type (sim_clock/reset)")
    return ResetSimulation


def init_node():
    """The runner's rospy node, once: the runner may start it early (runner._quiet_clock), else the Simulation."""
    if not rospy.core.is_initialized():
        rospy.init_node("scenario_runner", anonymous=True, disable_signals=True)


class Simulation:
    """The vehicle under test (the scenario's first) and the clock whose services are under `clock`."""

    def __init__(self, scenario, clock, recorder, full=False):
        """full: every topic a seed's picture shows from the first seed on (--all-reports); otherwise only what
        the criteria read, until full_feed()."""
        init_node()
        self._scenario, self._clock, self._rec = scenario, clock, recorder
        ns = "/" + scenario.vehicles[0].ns
        self._ns = ns
        # Every step's truth, one message per control period (ground_truth_batch) rather than one per step:
        # the same samples for a fifth of the messages (docs/performance.md#scenarios-seeds-through-reset).
        self._subs = [subscribe(ns + "/ground_truth_batch", TruthBatch, self._gt, queue_size=1000),
                      subscribe(ns + "/collision", Collision, self._collision, queue_size=100)]
        if "min_clearance" in scenario.criteria:
            self._subs.append(self._clearance_sub())
        self._picture_subs = []  # what only a picture shows: full_feed()
        self._connected = False  # every subscriber linked to its publishers (_connect)
        self._new_topics = set()  # subscribed since the last seed (full_feed)
        self._ran = False  # a seed has run
        self._proxies = {}  # the clock's services, by name (_call)
        self._start = rospy.get_param(clock + "/start_time", 1.0)  # s, the clock's tick 0 (SimClock's default)
        # s between clearance and dcx messages (config/vehicle.yaml's control_period; a fleet's default too)
        self._period = rospy.get_param(ns + "/motion/control_period", 0.05)
        self._step = rospy.get_param(ns + "/motion/step_period", 0.01)  # s between ground truth samples
        self._path_pub = rospy.Publisher(ns + "/reference_path", Path, queue_size=1, latch=True)
        if full:
            self.full_feed()

    def _clearance_sub(self):
        rec = self._rec
        return subscribe(self._ns + "/clearance", Clearance, lambda m: rec.clearance(
            m.header.stamp.to_sec(), m.distance, m.header.seq), queue_size=1000)

    def full_feed(self):
        """From the next seed on, also record cmd, dcx, clearance and /actors/states, which a seed's picture
        shows and no criterion reads (some five messages every control period for the runner's rospy,
        docs/performance.md). Call between seeds; the next waits until the new subscribers are linked."""
        if self._picture_subs:
            return
        ns, rec, before = self._ns, self._rec, set(self._fed())
        subs = [subscribe(ns + "/cmd", DriveCommand, lambda m: rec.command(
                    m.header.stamp.to_sec(), m.speed, m.curvature, m.header.seq), queue_size=1000),
                subscribe(ns + "/dcx", DcxState, lambda m: rec.dcx(
                    m.header.stamp.to_sec(), m.speed, m.curvature, m.header.seq), queue_size=1000)]
        if "min_clearance" not in self._scenario.criteria:
            subs.append(self._clearance_sub())
        if self._scenario.actors != "none":
            subs.append(subscribe("/actors/states", ActorStates, self._actors, queue_size=1000))
        self._picture_subs = subs
        self._connected = False
        self._new_topics = set(self._fed()) - before  # nothing of them came before the hold: _settle skips them

    def _fed(self):
        """The recorder's names of the per-period topics subscribed now (_settle waits for them)."""
        names = {"/ground_truth_batch": "gt", "/clearance": "clearance", "/dcx": "dcx"}
        return tuple(names[s.resolved_name[len(self._ns):]] for s in self._subs + self._picture_subs
                     if s.resolved_name[len(self._ns):] in names)

    def _gt(self, m):
        for i, stamp in enumerate(m.stamps):  # the batch's number goes with its first sample
            self._rec.ground_truth(stamp.to_sec(), m.x[i], m.y[i], m.yaw[i], m.speed[i], m.yaw_rate[i],
                                   m.header.seq if i == 0 else None)

    def _actors(self, m):
        states = [(a.name, a.pose.position.x, a.pose.position.y) for a in m.actors]
        self._rec.actors(m.header.stamp.to_sec(), states, m.header.seq)

    def _collision(self, m):
        if m.event == Collision.BEGIN:
            self._rec.collision(m.header.stamp.to_sec(), m.what, m.point.x, m.point.y, m.speed, m.header.seq)

    def _service(self, name):
        return self._clock + "/" + name

    def _call(self, name, srv_type, **request):
        """Calls the clock's service `name` through a proxy kept for the run: one lookup and one connection,
        not one of each per call (four calls a seed)."""
        proxy = self._proxies.get(name)
        if proxy is None:
            proxy = self._proxies[name] = rospy.ServiceProxy(self._service(name), srv_type, persistent=True)
        return proxy(**request)

    def _served(self, names):
        master = rosgraph.Master(rospy.get_name())
        try:
            for s in names:
                master.lookupService(self._service(s))
        except (rosgraph.MasterError, OSError):
            return False
        return True

    def ready(self):
        """True once the clock serves start, resume, step and reset; raises RuntimeError if reset is still missing
        HOLD_TIMEOUT after the others are served (a romeo without run-time reset)."""
        if not self._served(("start", "resume", "step")):
            return False
        if self._served(("reset",)):
            return True
        self._without_reset = getattr(self, "_without_reset", time.monotonic())
        if time.monotonic() - self._without_reset > HOLD_TIMEOUT:
            raise RuntimeError("the clock serves %s but no %s" % (self._service("step"), self._service("reset")))
        return False

    def publish_path(self):
        """The scenario's path as nav_msgs/Path in map, latched on /<ns>/reference_path (none: nothing)."""
        if not self._scenario.path:
            return
        msg = Path()
        msg.header.frame_id = "map"
        pts = self._scenario.path
        for i, (x, y) in enumerate(pts):
            a, b = (pts[i], pts[i + 1]) if i + 1 < len(pts) else (pts[i - 1], pts[i])
            yaw = math.atan2(b[1] - a[1], b[0] - a[0])
            pose = PoseStamped()
            pose.header.frame_id = "map"
            pose.pose.position.x, pose.pose.position.y = x, y
            pose.pose.orientation.z, pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
            msg.poses.append(pose)
        self._path_pub.publish(msg)

    def start(self):
        self._call("start", Empty)

    def _hold(self, check, timeout=HOLD_TIMEOUT):
        """Holds the clock (step 0); returns the time it holds at (what came before it: _settle)."""
        deadline = time.monotonic() + timeout
        while True:  # a step before time starts (participants still joining) answers false and holds there
            answer = self._call("step", StepSimulation, steps=0)
            if answer.success:
                break
            check()
            if time.monotonic() > deadline:
                raise RuntimeError("%s 0: %s" % (self._service("step"), answer.message))
        return answer.held_at.to_sec()

    def _connect(self, check):
        """Waits until each subscriber is connected to its topic's publishers: the simulation's own (ground_truth,
        dcx, clearance, collision, /actors/states) always, cmd if anyone publishes it. A subscriber connects on
        its own thread some time after the publisher appears (rospy retries a refused connection a second
        later), and time may start before: a seed's first messages would be lost."""
        master = rosgraph.Master(rospy.get_name())
        deadline = time.monotonic() + HOLD_TIMEOUT
        while True:
            published = {topic for topic, _ in master.getSystemState()[0]}
            missing = [sub.resolved_name for sub in self._subs + self._picture_subs if sub.get_num_connections() == 0 and
                       (sub.resolved_name in published or sub.resolved_name != self._ns + "/cmd")]
            if not missing:
                return
            check()
            if time.monotonic() > deadline:
                raise RuntimeError("the runner's subscribers to %s have no connection to a publisher after %.0f s"
                                   % (", ".join(missing), HOLD_TIMEOUT))
            time.sleep(0.01)

    def run_seed(self, seed, progress_timeout, check):
        """Resets to `seed`, runs until the recorder says the seed ended, holds; the seed's Track."""
        held = self._hold(check, HOLD_TIMEOUT if self._ran else START_TIMEOUT)
        if not self._connected:
            self._connect(check)  # held: nothing of the seed is published before the reset below
            self._connected = True
        self._settle(held, check, skip=self._new_topics)  # nothing of the time before is still on its way
        self._new_topics = set()
        # before the reset: what it publishes is the seed's
        self._rec.begin(seed, fresh=not self._ran and abs(held - self._start) <= TOLERANCE)
        self._ran = True
        answer = self._call("reset", _reset_type(), use_seed=True, seed=seed)
        if not answer.success:
            raise RuntimeError("%s seed %d: %s" % (self._service("reset"), seed, answer.message))
        self._start = answer.held_at.to_sec()
        self._rec.start(self._start)
        resumed = self._call("resume", Trigger)
        if not resumed.success:
            raise RuntimeError("%s: %s" % (self._service("resume"), resumed.message))
        newest, since = None, time.monotonic()
        while not self._rec.ended.wait(0.2):
            check()
            if self._rec.newest != newest:
                newest, since = self._rec.newest, time.monotonic()
            elif time.monotonic() - since > progress_timeout:
                raise RuntimeError("seed %d: simulated time has not moved for %.0f s of wall time (at %s s); the "
                                   "simulator's log names who holds it" % (seed, progress_timeout, newest))
        held = self._hold(check)
        self._settle(held, check)
        track = self._rec.finish()
        gap = truth_gap(track, self._step)
        if gap:
            raise RuntimeError("seed %d: no ground truth from t=%.2f to %.2f s (messages lost on the way, or a "
                               "subscriber connected late): no verdict on part of a run" % (seed, gap[0], gap[1]))
        return track

    def _settle(self, held, check, skip=()):
        """Waits until the topics it records that are published every control period (ground_truth_batch, and
        clearance and dcx when recorded; not those in skip, subscribed while held) have their last message at
        or before `held` in: what was published before the hold is then recorded (the steps after
        the last period's batch are not published before a reset, nor needed: a seed ends at a sample that
        came in)."""
        due = held - self._period + TOLERANCE
        if due < self._start:
            return  # held within the first period: nothing published since time (re)started
        deadline = time.monotonic() + HOLD_TIMEOUT
        fed = tuple(t for t in self._fed() if t not in skip)
        while not self._rec.wait_last(fed, due, 0.2):
            check()
            if time.monotonic() > deadline:
                raise RuntimeError("held at %.3f s, but the last %s are stamped %s"
                                   % (held, ", ".join(fed), {k: self._rec.last.get(k) for k in fed}))
