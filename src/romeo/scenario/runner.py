"""`rosrun romeo scenario run FILE [options]` (docs/scenarios.md): the simulator on simulated time, the system
under test started once, the seeds one after another through /sim_clock/reset, each seed's ground truth
recorded and judged by the scenario's criteria; a table, JUnit XML and a report folder. Exit status: 0 when
every verdict is the expected one (without `expect`: every criterion passed in every seed), 1 when not,
2 when the file is bad or the run could not be made. Standalone it starts a roscore if none runs; as a
rostest <test> it uses the test's master and writes its JUnit where rostest asks (--gtest_output)."""
import argparse
import os
import signal
import sys
import time

import rosgraph
import rospkg

from romeo.scenario import criteria, jobs, junit, outcome, schema, table, world_plan
from romeo.scenario.processes import Processes, SutNodes, sim_command, sut_command
from romeo.scenario.recorder import Recorder

READY_TIMEOUT = 120.0  # s of wall time for the simulator's services and the participants' joins
PROGRESS_TIMEOUT = 60.0  # s of wall time without a new ground_truth before a seed is given up
ROSOUT_WAIT = 10.0  # s of wall time for the roscore's rosout to register (_quiet_clock)


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="scenario", description="Run a scenario file's seeds and judge them.")
    sub = ap.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run a scenario file")
    run.add_argument("file")
    run.add_argument("--seeds", type=_count, help="run seeds 0..N-1 instead of the file's")
    run.add_argument("--real-time-factor", type=float, default=0.0, help="0 (default): flat out")
    run.add_argument("--jobs", type=_count, default=1,
                     help="split the seeds over N simulators, each with a roscore of its own (default 1)")
    run.add_argument("--report", help="the report folder (default: ./scenario_reports/<name>)")
    run.add_argument("--all-reports", action="store_true", help="a picture of every seed, not only of those that failed a criterion")
    run.add_argument("--junit", help="write JUnit XML here")
    run.add_argument("--gtest_output", help="xml:FILE, as rostest passes it: the JUnit file")
    run.add_argument("--text", action="store_true", help=argparse.SUPPRESS)  # rostest --text: ours is text anyway
    run.add_argument("--expect", help="pass, or the criteria expected to fail (comma-separated); over the file's")
    run.add_argument("--participants", help="YAML list of the exact participants the clock waits for "
                     "(default: the nodes of the system under test's launch file; [] for none)")
    run.add_argument("--run-on-after-collision", action="store_true",
                     help="with no_collision, run a seed on after a collision (default: it ends there)")
    run.add_argument("--run-on-after-goal", action="store_true",
                     help="run a seed on after it reaches the goal, to its time limit (default: it ends there)")
    # A job of --jobs (jobs.py): its seeds, where its outcomes and its processes' logs go.
    run.add_argument("--seed-list", help=argparse.SUPPRESS)
    run.add_argument("--outcomes", help=argparse.SUPPRESS)
    run.add_argument("--logs", help=argparse.SUPPRESS)
    run.add_argument("--manager-threads", type=_count, help=argparse.SUPPRESS)
    sub.add_parser("check", help="validate scenario files").add_argument("files", nargs="+")
    return ap.parse_args(argv)


def _count(text):
    n = int(text)
    if n < 1:
        raise argparse.ArgumentTypeError("must be >= 1, got %d" % n)
    return n


def _resolver(pkg):
    return rospkg.RosPack().get_path(pkg)


def _expected(args, scenario):
    if args.expect is None:
        return scenario.expect or []
    if args.expect == "pass":
        return []
    names = [n.strip() for n in args.expect.split(",") if n.strip()]
    unknown = [n for n in names if n not in scenario.criteria]
    if unknown:
        raise schema.ScenarioError(["--expect: %s: not a criterion of %s" % (", ".join(unknown), scenario.source)])
    return names


def _bar(done, total, line):
    """A line per finished seed; on a terminal also a bar, redrawn below the lines."""
    if sys.stdout.isatty():
        width = 30
        filled = width * done // max(1, total)
        bar = "[%s%s] %d/%d seeds" % ("#" * filled, "." * (width - filled), done, total)
        sys.stdout.write("\r\033[K" + (line + "\n" if line else "") + bar)
    elif line:
        sys.stdout.write("%s  (%d/%d)\n" % (line, done, total))
    sys.stdout.flush()


def _participants(text):
    try:
        names = schema.yaml.safe_load(text) or []
    except schema.yaml.YAMLError as e:
        raise RuntimeError("--participants: not YAML: %s" % e)
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        raise RuntimeError("--participants: must be a list of node names, got %r" % text)
    return names


def verdict_ok(results_by_seed, expected):
    """True when each criterion expected to fail failed and every other passed, in every seed."""
    return all(r.passed == (r.name not in expected) for rs in results_by_seed.values() for r in rs)


def _seed_line(seed, o, expected):
    results = outcome.results_of(o)
    bad = [r.name for r in results if r.passed == (r.name in expected)]
    line = "seed %d: %s, %.2f s simulated (%s) in %.2f s" % (
        seed, "as expected" if not bad else "UNEXPECTED " + ", ".join(bad), o["end"], o["end_reason"], o["seconds"])
    for r in results:
        if not r.passed:
            line += "\n  " + r.message
    return line


def _passthrough(args, report_dir):
    """The options a job of --jobs runs with, as one runner was given them."""
    out = ["--real-time-factor", repr(args.real_time_factor), "--report", report_dir]
    if args.expect is not None:
        out += ["--expect", args.expect]
    if args.participants is not None:
        out += ["--participants", args.participants]
    return (out + ["--all-reports"] * args.all_reports + ["--run-on-after-collision"] * args.run_on_after_collision +
            ["--run-on-after-goal"] * args.run_on_after_goal)


def _quiet_clock(procs):
    """The roscore just started by the runner: its rosout, and the runner's rospy, keep wall time. Both start
    before /use_sim_time is set (ROS reads it once, at a node's start), so neither hears /clock, a message
    every control period to each that neither needs: rosout stamps nothing, the runner times on its own
    clock (docs/performance.md#scenarios-seeds-through-reset)."""
    from romeo.scenario.ros_io import init_node
    master = rosgraph.Master("/scenario_runner")

    def rosout_up():
        try:
            master.lookupNode("/rosout")
            return True
        except (rosgraph.MasterError, OSError):
            return False
    try:
        procs.wait(rosout_up, ROSOUT_WAIT, "rosout")
    except RuntimeError:
        pass  # a roscore without rosout, or a slow one: it then hears /clock, which costs only time
    init_node()


def run(args):
    scenario = schema.load(args.file, _resolver)
    if args.seeds is not None:
        scenario.seeds = list(range(args.seeds))
    if args.seed_list:
        scenario.seeds = [int(s) for s in args.seed_list.split(",")]
    expected = _expected(args, scenario)
    junit_path = args.junit or (args.gtest_output[4:] if args.gtest_output and
                                args.gtest_output.startswith("xml:") else None)
    report_dir = args.report or os.path.join("scenario_reports", scenario.name)
    if args.jobs > 1 and len(scenario.seeds) > 1:
        return _run_jobs(args, scenario, expected, junit_path, report_dir)
    from rospy.exceptions import ROSException  # rospy and romeo's messages only when running
    from romeo.scenario.ros_io import Simulation
    procs = Processes(args.logs or os.path.join(report_dir, "logs"))
    results, seconds, outcomes, error, nodes = {}, {}, {}, None, None
    try:
        # What starts takes seconds of wall time each: roslaunch --nodes runs while the master starts, and the
        # system under test starts beside the simulator (its participants join once the clock serves
        # /lockstep/join; time starts only when they have, at sim.start()). fleet_manager writes only its
        # nodelets' parameters, so those the system under test's launch sets in the vehicle's namespace stay.
        nodes = SutNodes(scenario) if args.participants is None else None
        if procs.ensure_master():
            _quiet_clock(procs)
        participants = nodes.get() if nodes else _participants(args.participants)
        command, clock = sim_command(scenario, scenario.seeds[0], args.real_time_factor, participants, procs.log_dir,
                                     args.manager_threads)
        # fleet.launch sets it too, but the system under test may read it first: its nodes then keep ROS time
        # from /clock from their start
        rosgraph.Master("/scenario_runner").setParam("/use_sim_time", True)
        procs.start("simulator", command)
        procs.start("system_under_test", sut_command(scenario))
        stop_at_collision = bool(scenario.criteria.get("no_collision")) and not args.run_on_after_collision
        recorder = Recorder(scenario, stop_at_collision, stop_at_goal=not args.run_on_after_goal)
        sim = Simulation(scenario, clock, recorder, full=args.all_reports)
        procs.wait(sim.ready, READY_TIMEOUT, "simulator services under %s" % clock)
        sim.publish_path()
        sim.start()
        print("scenario %s: %d seeds, %s, participants %s" % (scenario.name, len(scenario.seeds),
              "flat out" if args.real_time_factor == 0 else "real-time factor %g" % args.real_time_factor,
              participants or "none"))
        obstacles = world_plan.world_obstacles(scenario.world)
        _bar(0, len(scenario.seeds), "")
        drawn = args.all_reports  # every topic of a picture is recorded (Simulation.full_feed)
        for k, seed in enumerate(scenario.seeds):
            t0 = time.monotonic()
            track = sim.run_seed(seed, PROGRESS_TIMEOUT, lambda: procs.check("seed %d" % seed))
            seconds[seed] = time.monotonic() - t0
            results[seed] = criteria.evaluate(scenario, track)
            outcomes[seed] = outcome.of_seed(seed, track, results[seed], seconds[seed])
            bad = [r.name for r in results[seed] if r.passed == (r.name in expected)]
            # A picture of every seed that failed a criterion (expected or not: the report shows where), or of all.
            if bad or args.all_reports or any(not r.passed for r in results[seed]):
                from romeo.scenario import report  # matplotlib only when drawing (table.py)
                if not args.all_reports and not drawn:
                    track = _replayed(sim, seed, track, lambda: procs.check("seed %d again" % seed))
                drawn = True  # from now on every seed records what its picture shows: failures come in runs
                report.write_seed(os.path.join(report_dir, "seed_%d.png" % seed), scenario, track, results[seed],
                                  obstacles)
            if args.outcomes:
                with open(args.outcomes, "a") as f:
                    f.write(outcome.dumps(outcomes[seed]) + "\n")
            _bar(k + 1, len(scenario.seeds), _seed_line(seed, outcomes[seed], expected))
        if sys.stdout.isatty():
            print()
    except (RuntimeError, ROSException) as e:  # ROSException: a service call that failed (rospy's own)
        error = str(e)
    finally:
        if nodes:
            nodes.cancel()
        procs.stop()
    if args.outcomes:  # a job of --jobs: the runner that started it reports
        if error:
            print("scenario %s: %s" % (scenario.name, error), file=sys.stderr)
        return 2 if error else (0 if verdict_ok(results, expected) else 1)
    return _finish(scenario, results, seconds, outcomes, expected, error, junit_path, report_dir)


def _replayed(sim, seed, track, check):
    """A seed that ran on the criteria's topics only, run again with everything its picture shows (cmd, dcx,
    clearance, the actors): a reset to the same seed replays it bit for bit, which the ground truth of the
    two runs must show; the second run's Track."""
    sim.full_feed()
    again = sim.run_seed(seed, PROGRESS_TIMEOUT, check)
    if outcome.track_digest(again) != outcome.track_digest(track):
        raise RuntimeError("seed %d did not replay: run again for its picture, its ground truth differs from its "
                           "first run's (docs/scenarios.md)" % seed)
    return again


def _run_jobs(args, scenario, expected, junit_path, report_dir):
    """--jobs: the seeds dealt to parallel workers (jobs.py); the table, JUnit and report as one runner's."""
    sets = jobs.split(scenario.seeds, args.jobs)
    workers = jobs.Jobs(os.path.abspath(args.file), sets, os.path.join(report_dir, "logs"),
                        _passthrough(args, os.path.abspath(report_dir)) +
                        ["--manager-threads", str(jobs.manager_threads(len(sets), os.cpu_count() or 1))])
    results, seconds, outcomes = {}, {}, {}
    print("scenario %s: %d seeds in %d jobs (a roscore, simulator and system under test each), %s" % (
        scenario.name, len(scenario.seeds), len(sets),
        "flat out" if args.real_time_factor == 0 else "real-time factor %g" % args.real_time_factor))
    _bar(0, len(scenario.seeds), "")

    def taken(o):
        seed = o["seed"]
        outcomes[seed], seconds[seed], results[seed] = o, o["seconds"], outcome.results_of(o)
        _bar(len(results), len(scenario.seeds), _seed_line(seed, o, expected))
    try:
        workers.start()
        error = workers.follow(taken)
    finally:
        workers.stop()
    if sys.stdout.isatty():
        print()
    missing = [s for s in scenario.seeds if s not in results]
    if missing and not error:
        error = "no outcome for seed(s) %s" % ",".join(map(str, missing))
    return _finish(scenario, results, seconds, outcomes, expected, error, junit_path, report_dir)


def _finish(scenario, results, seconds, outcomes, expected, error, junit_path, report_dir):
    """The table, table.txt, results.json and JUnit of the seeds run; the exit status."""
    if results:
        print(table.table(scenario, results))
    os.makedirs(report_dir, exist_ok=True)
    with open(os.path.join(report_dir, "table.txt"), "w") as f:
        f.write(table.table(scenario, results) + "\n")
    outcome.write_all(os.path.join(report_dir, "results.json"), outcomes)
    cases = junit.cases(results, expected, seconds)
    if error:
        print("scenario %s: %s" % (scenario.name, error), file=sys.stderr)
        cases.append(junit.Case("run", failure="the run stopped: " + error))
    if junit_path:
        junit.write(junit_path, [(scenario.name, cases)])
    if error:
        return 2
    ok = verdict_ok(results, expected)
    print("%s: %s (report: %s)" % (scenario.name, "as expected" if ok else "FAILED", report_dir))
    return 0 if ok else 1


def _terminated(signum, frame):
    raise SystemExit("scenario: terminated (signal %d)" % signum)  # so that the started processes are stopped


def main(argv=None):
    import rospy
    signal.signal(signal.SIGTERM, _terminated)  # rostest's time-limit, a CI's cancel
    args = parse_args(rospy.myargv(argv if argv is not None else sys.argv)[1:])
    try:
        if args.command == "check":
            bad = 0
            for f in args.files:
                try:
                    schema.load(f, _resolver)
                    print("%s: ok" % f)
                except (schema.ScenarioError, OSError) as e:
                    print(e, file=sys.stderr)
                    bad += 1
            return 2 if bad else 0
        return run(args)
    except (schema.ScenarioError, OSError) as e:
        print(e, file=sys.stderr)
        return 2
    except RuntimeError as e:
        print("scenario: %s" % e, file=sys.stderr)
        return 2
