#!/usr/bin/env python3
"""Where the CPU of a romeo process goes, from a perf recording with call graphs
(`perf record -e cpu-clock --call-graph dwarf`): every sample is given to the innermost frame of its call
chain that names a component (the caster, the barrier, roscpp's publish, ...), so the cost of a library
call lands on the component that made it (a malloc in a publisher is the publisher's). Prints the split in
CPU us per vehicle and simulated second (given --vehicle-seconds) and in %, and the CPU by thread role.
Used by scripts/scale_benchmark --profile; standalone: profile_split.py perf.data --vehicle-seconds X."""
import argparse
import collections
import re
import subprocess
import sys

# (component, pattern on the demangled function name); the first match walking from the leaf outwards wins.
CATEGORIES = [
    ("cast: world voxels", r"romeo::RayCaster::"),
    ("cast: other vehicles", r"romeo::castBox|romeo::CastScene::|romeo::BodyGrid"),
    ("registry of vehicles", r"romeo::FleetRegistry|romeo::extrapolate|romeo::BodySnapshot"),
    ("collision check", r"romeo::Collider|romeo::WorldSweep|romeo::sweepPair|romeo::pairAt|romeo::separation|"
                        r"romeo::pointDistance|romeo::place\(|romeo::vehicleMotion|romeo::trackMotion|"
                        r"romeo::CollisionMonitor|romeo::ObstacleGrid"),
    ("lockstep: barrier, clock", r"romeo::StepBarrier|romeo::SimClock|romeo::BarrierMember|romeo::ScopedReport"),
    ("serialisation", r"ros::serialization::|serializeMessage|ros::SerializedMessage|deserialize"),
    ("publish: roscpp lookup, global lock", r"ros::TopicManager::publish|ros::TopicManager::lookupPublication|"
                                            r"ros::TopicManager::getNumSubscribers|ros::TopicManager::incrementSequence"),
    ("TCP transport", r"ros::TransportTCP|ros::Connection::|ros::PollSet|ros::PollManager|ros::TransportPublisherLink|"
                      r"ros::TransportSubscriberLink|ros::TopicManager::processPublishQueues|"
                      r"ros::Publication::processPublishQueue|ros::Publication::enqueueMessage"),
    ("worker pool: looking for work", r"romeo::WorkerPool::work"),
    ("in-process delivery: queues, nodelet dispatch", r"ros::Publication::|ros::IntraProcess|ros::Subscription::|"
                                                     r"ros::SubscriptionQueue|ros::CallbackQueue::|nodelet::detail::|"
                                                     r"romeo::queueCall|romeo::FunctionCallback|ros::Publisher::|"
                                                     r"romeo::NumberedPublisher|ros::MessageEvent|ros::SubscriptionCallbackHelper|"
                                                     r"romeo::SerialQueue|romeo::WorkerPool"),
    ("physics step", r"romeo::VehicleModel|romeo::DcxMeasurementModel|romeo::WheelSpin|romeo::CommandInput|"
                     r"romeo::MotionSimulator|romeo::DcxPublisher|romeo::JointStatesPublisher|romeo::jointStatesOf|"
                     r"romeo::CommandGuard"),
    ("laser (beams, noise, message)", r"romeo::Laser|romeo::scanOf|romeo::rep117"),
    ("sonar (cones, noise, messages)", r"romeo::Sonar|romeo::rangeOf"),
    ("gps", r"romeo::Gnss|romeo::Gps|GeographicLib::|romeo::navSatFixOf|romeo::velocityOf"),
    ("gyro", r"romeo::Gyro|romeo::imuOf|romeo::GaussMarkov"),
    ("odometry", r"romeo::OdometryPublisher|romeo::OdometryIntegrator"),
    ("tf: odom, map->odom, link frames", r"tf2_ros::|tf2::|romeo::JointTf|romeo::GroundTruthTf"),
    ("truth feed", r"romeo::TruthFeed"),
    ("command player", r"romeo::CommandPlayer|romeo::CommandScript"),
    ("benchmark consumer", r"romeo::SensorConsumer|romeo::VehicleTally|romeo::FleetTally|romeo::FleetTallyPublisher|"
                           r"romeo::consumedSecondOf"),
    ("ROS time", r"ros::Time::now|ros::TimeBase|ros::Time::"),
    ("XML-RPC, master", r"XmlRpc::|ros::XMLRPCManager|ros::master::"),
    ("logging", r"ros::console::|log4cxx::"),
]
COMPILED = [(name, re.compile(p)) for name, p in CATEGORIES]
# The registry's answers to the collision check are the check's cost too (issue 20's budget counts them): a
# registry sample under the Collider gets a row of its own.
COLLIDER = re.compile(r"romeo::Collider::")

# Thread roles by the outermost recognisable frame.
ROLES = [
    ("nodelet worker", r"CallbackQueueManager::workerThread"),
    ("worker pool", r"romeo::WorkerPool::work"),
    ("nodelet manager (dispatch)", r"CallbackQueueManager::managerThread"),
    ("clock", r"romeo::SimClock::run"),
    ("roscpp poll (TCP)", r"PollManager::threadFunc"),
    ("roscpp XML-RPC", r"XMLRPCManager::serverThreadFunc"),
    ("spinner", r"ros::spin|ros::SingleThreadedSpinner|ros::MultiThreadedSpinner|ros::AsyncSpinner|main"),
]
ROLES_C = [(name, re.compile(p)) for name, p in ROLES]


def samples(perf_data):
    """Yields (tid, period ns, [function names, leaf first]) from `perf script`."""
    out = subprocess.run(["perf", "script", "-i", perf_data, "-F", "tid,period,ip,sym"], capture_output=True,
                         text=True, errors="replace").stdout
    tid, period, frames = None, 0, []
    for line in out.splitlines():
        if not line.strip():
            if tid is not None:
                yield tid, period, frames
            tid, period, frames = None, 0, []
            continue
        if not line.startswith("\t"):
            parts = line.split()
            tid, period = int(parts[0]), int(parts[1]) if len(parts) > 1 else 0
            continue
        f = line.strip().split(None, 1)
        frames.append(f[1] if len(f) > 1 else "")
    if tid is not None:
        yield tid, period, frames


def categorise(frames):
    for f in frames:
        for name, rx in COMPILED:
            if rx.search(f):
                if name == "registry of vehicles" and any(COLLIDER.search(g) for g in frames):
                    return "registry: the collision check's questions"
                return name
    if frames and all(not f.startswith(("romeo::", "ros::")) for f in frames) and frames[-1] in ("", "[unknown]"):
        return "kernel, unknown frames"
    return "other"


def role(frames):
    for f in reversed(frames):
        for name, rx in ROLES_C:
            if rx.search(f):
                return name
    return "other thread"


def split(perf_data, leaves=False):
    cats = collections.Counter()
    roles = collections.Counter()
    threads = collections.defaultdict(collections.Counter)
    other = collections.Counter()
    total = 0
    for tid, period, frames in samples(perf_data):
        c = categorise(frames)
        cats[c] += period
        r = role(frames)
        roles[r] += period
        threads[r][tid] += period
        total += period
        if leaves and c == "other" and frames:
            other[frames[0]] += period
    return cats, roles, threads, other, total


def report(perf_data, vehicle_seconds=None, wall=None, leaves=False, out=sys.stdout):
    cats, roles, threads, other, total = split(perf_data, leaves)
    if total == 0:
        print("profile: no samples", file=out)
        return
    unit = "us/veh-s" if vehicle_seconds else "ms"
    scale = (1e-3 / vehicle_seconds) if vehicle_seconds else 1e-6
    print(f"{'component':<48} {unit:>10} {'%':>6}", file=out)
    for name, ns in cats.most_common():
        print(f"{name:<48} {ns * scale:>10.1f} {100.0 * ns / total:>6.1f}", file=out)
    print(f"{'total':<48} {total * scale:>10.1f} {100.0:>6.1f}", file=out)
    print(f"{'thread role':<48} {'CPU %' if wall else 'ms':>10} {'threads':>7}", file=out)
    for name, ns in roles.most_common():
        v = 100.0 * ns * 1e-9 / wall if wall else ns * 1e-6
        print(f"{name:<48} {v:>10.1f} {len(threads[name]):>7}", file=out)
    if leaves:
        print("unattributed leaves:", file=out)
        for f, ns in other.most_common(25):
            print(f"  {100.0 * ns / total:5.1f}%  {f}", file=out)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("perf_data")
    p.add_argument("--vehicle-seconds", type=float, help="vehicles x simulated seconds recorded")
    p.add_argument("--wall", type=float, help="wall seconds recorded (for CPU %% per thread role)")
    p.add_argument("--leaves", action="store_true", help="list the leaf functions of unattributed samples")
    a = p.parse_args()
    report(a.perf_data, a.vehicle_seconds, a.wall, a.leaves)


if __name__ == "__main__":
    main()
