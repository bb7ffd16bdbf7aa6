#!/usr/bin/env python3
"""Rules of the tree that a compiler does not check, as a JUnit result for catkin_test_results.

- core_is_ros_free: no file of the core (include/romeo/core, src/core) includes a ROS header, a
  generated message, or the ROS layer; the core builds with std, Eigen, OctoMap and GeographicLib.
- layers_point_down: the ROS layer never includes the nodelets.
- hardware_needs_no_simulator: the drivers (ros/hw, nodelets/hw) reach no simulation-only header
  (simulators, emulators, the lockstep barrier, the fleet), directly or through other headers.
- cites_only_itself: no file cites a document outside the repository.
- no_process_singletons: nothing keeps a process-wide world, fleet registry or lockstep barrier (a
  `static` of those types, or an `instance()` of them); the one ManagerContext of a manager is looked up
  (managerContext()) only by the nodelets and the process hosting them (src/fleet_manager.cpp), which
  hand it on by reference.
- mutants_still_apply: every mutant of test/mutants.txt still finds its text exactly once
  (`scripts/mutation_check --check`, no build): a refactor that moves a mutant's line is noticed when it
  lands, not at the next on-demand mutation run, which refuses the whole list.

Usage: check_tree.py [--root DIR] [--junit FILE]; exits 1 if a rule is broken, naming file and line.
"""
import argparse
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'scripts'))
import junit_file  # noqa: E402

# Include prefixes of ROS 1 packages (and of what catkin generates for our messages).
ROS_PREFIXES = ('ros/', 'nodelet/', 'pluginlib/', 'tf2_ros/', 'tf2_msgs/', 'tf2_geometry_msgs/',
                'tf2_eigen/', 'tf/', 'sensor_msgs/', 'geometry_msgs/', 'nav_msgs/', 'std_msgs/',
                'std_srvs/', 'rosgraph_msgs/', 'visualization_msgs/', 'diagnostic_msgs/',
                'diagnostic_updater/', 'urdf/', 'rosbag/', 'topic_tools/', 'message_filters/',
                'xmlrpcpp/', 'XmlRpc', 'roscpp/', 'rostest/', 'romeo/ros/', 'romeo/nodelets/')
# Generated message headers: romeo/DriveCommand.h, romeo/DcxState.h, ... (CamelCase at the top level).
GENERATED = re.compile(r'^romeo/[A-Z][A-Za-z0-9]*\.h$')
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')
SKIP_DIRS = {'.git', '.ws', '__pycache__'}
TEXT_EXT = ('.h', '.hpp', '.cpp', '.cc', '.c', '.py', '.md', '.yaml', '.yml', '.launch', '.test', '.xml',
            '.txt', '.cmake', '.urdf', '.rviz', '.msg', '.srv', '.sh', '')


def files_under(root, *parts):
    for part in parts:
        base = os.path.join(root, part)
        for d, dirs, names in os.walk(base):
            dirs[:] = [x for x in dirs if x not in SKIP_DIRS]
            for n in sorted(names):
                yield os.path.join(d, n)


def includes(path):
    with open(path, encoding='utf-8', errors='replace') as f:
        for no, line in enumerate(f, 1):
            m = INCLUDE.match(line)
            if m:
                yield no, m.group(1)


def rel(root, path):
    return os.path.relpath(path, root)


def core_is_ros_free(root):
    bad = []
    for p in files_under(root, 'include/romeo/core', 'src/core'):
        for no, inc in includes(p):
            if inc.startswith(ROS_PREFIXES) or GENERATED.match(inc):
                bad.append('%s:%d includes <%s>' % (rel(root, p), no, inc))
    return bad


def layers_point_down(root):
    bad = []
    for p in files_under(root, 'include/romeo/ros', 'src/ros'):
        for no, inc in includes(p):
            if inc.startswith('romeo/nodelets/'):
                bad.append('%s:%d includes <%s>' % (rel(root, p), no, inc))
    return bad


def include_closure(root, path, seen=None):
    """Every repository header `path` reaches through #include "romeo/..." (transitively)."""
    seen = set() if seen is None else seen
    for _, inc in includes(path):
        header = os.path.join(root, 'include', inc)
        if inc.startswith('romeo/') and inc not in seen and os.path.isfile(header):
            seen.add(inc)
            include_closure(root, header, seen)
    return seen


# What only the simulation has: its components, the device emulators, the lockstep and the fleet.
SIMULATION_ONLY = ('romeo/ros/sim/', 'romeo/ros/emu/', 'romeo/core/time/step_barrier.h', 'romeo/core/fleet/',
                   'romeo/ros/common/barrier_member.h')


def hardware_needs_no_simulator(root):
    """The hardware drivers (ros/hw, nodelets/hw) reach no simulation-only header, even through others."""
    bad = []
    for p in files_under(root, 'include/romeo/ros/hw', 'src/ros/hw', 'src/nodelets/hw'):
        for inc in sorted(include_closure(root, p)):
            if inc.startswith(SIMULATION_ONLY):
                bad.append('%s reaches <%s>' % (rel(root, p), inc))
    if not list(files_under(root, 'src/ros/hw')):
        bad.append('src/ros/hw: no driver found (the rule would pass on nothing)')
    return bad


def cites_only_itself(root):
    pattern = re.compile(r'REFERENCE\.md|\.\./shared/|/work/shared')
    me = os.path.abspath(__file__)
    bad = []
    for p in files_under(root, '.'):
        if os.path.abspath(p) == me or not p.endswith(TEXT_EXT) or os.path.basename(p) == 'rviz.png':
            continue
        try:
            with open(p, encoding='utf-8') as f:
                for no, line in enumerate(f, 1):
                    if pattern.search(line):
                        bad.append('%s:%d cites an outside document: %s' % (rel(root, p), no, line.strip()[:100]))
        except UnicodeDecodeError:
            continue
    return bad


SHARED_TYPES = r'(World|WorldCache|FleetRegistry|StepBarrier|ManagerContext)'
SINGLETON = re.compile(r'\bstatic\s+(const\s+)?(romeo::)?%s\b(?!::)|\b%s::instance\s*\(' % (SHARED_TYPES, SHARED_TYPES))
CONTEXT_LOOKUP = re.compile(r'\bmanagerContext\s*\(\s*\)')
CONTEXT_HOME = 'src/ros/common/manager_context.cpp'


def no_process_singletons(root):
    bad = []
    for p in files_under(root, 'include', 'src'):
        r = rel(root, p)
        if not r.endswith(('.h', '.cpp')) or r == CONTEXT_HOME:
            continue
        lookup_allowed = r.startswith('src/nodelets/') or r == 'src/fleet_manager.cpp' or \
            r == 'include/romeo/ros/common/manager_context.h'
        with open(p, encoding='utf-8', errors='replace') as f:
            for no, line in enumerate(f, 1):
                code = line.split('//')[0]
                if SINGLETON.search(code):
                    bad.append('%s:%d keeps a process-wide instance: %s' % (r, no, line.strip()[:100]))
                if CONTEXT_LOOKUP.search(code) and not lookup_allowed:
                    bad.append('%s:%d looks the manager context up below the nodelets (take it by reference): %s'
                               % (r, no, line.strip()[:100]))
    return bad


def mutants_still_apply(root):
    script = os.path.join(root, 'scripts', 'mutation_check')
    run = subprocess.run([sys.executable, script, '--check', '--list', os.path.join(root, 'test', 'mutants.txt'),
                          '--build', os.path.join(root, '.ws', 'build')],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, timeout=120)
    return [] if run.returncode == 0 else [line for line in run.stdout.splitlines() if line.strip()]


RULES = [core_is_ros_free, layers_point_down, hardware_needs_no_simulator, cites_only_itself, no_process_singletons,
         mutants_still_apply]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--root', default=os.path.normpath(os.path.join(here, '..', '..')))
    ap.add_argument('--junit')
    args = ap.parse_args()
    results = []
    for rule in RULES:
        t0 = time.monotonic()
        bad = rule(args.root)
        results.append((rule.__name__, bad, time.monotonic() - t0))
        print('%s: %s' % (rule.__name__, 'ok' if not bad else 'BROKEN'))
        for b in bad:
            print('  ' + b)
    failures = sum(1 for _, bad, _ in results if bad)
    if args.junit:
        junit_file.write(args.junit, 'romeo.tree',
                         [(name, secs, ('%d violation(s)' % len(bad), '\n'.join(bad)) if bad else None)
                          for name, bad, secs in results])
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
