#!/usr/bin/env python3
"""Names the failed tests of a results tree (catkin's test_results) in a few lines each, so the end of a
CI log, often all that is kept of it, says what failed. Usage: failed_tests.py RESULTS_DIR [MAX_LINES [ROS_LOG_DIR]]. With ROS_LOG_DIR, also the
processes that died there (a test node that crashes leaves no results: "did not generate test results")."""
import glob
import os
import re
import sys
import xml.etree.ElementTree as ET


def failures(results):
    """(file, case, message lines) for each failed or errored test case; a file that does not parse is
    one failure of its own (catkin_test_results counts it so too)."""
    for path in sorted(glob.glob(os.path.join(results, '**', '*.xml'), recursive=True)):
        name = os.path.relpath(path, results)
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as e:
            yield name, '(file)', ['does not parse: %s' % e]
            continue
        named = 0
        for case in root.iter('testcase'):
            for kind in ('failure', 'error'):
                for bad in case.findall(kind):
                    named += 1
                    text = (bad.get('message') or '') + '\n' + (bad.text or '')
                    lines = [l for l in text.splitlines() if l.strip()]
                    yield name, '%s.%s' % (case.get('classname'), case.get('name')), lines
        # catkin_test_results judges by the suites' counts: a count without a case to show is named too.
        counted = sum(int(s.get('failures') or 0) + int(s.get('errors') or 0) for s in root.iter('testsuite'))
        if counted > named:
            yield name, '(suite)', ['%d failures or errors counted, %d shown above' % (counted, named)]


def deaths(log_dir):
    """roslaunch's "process has died" lines of the rostest logs under log_dir, with their exit codes."""
    died = re.compile(r'\[([^\]]+)\] process has died \[pid \d+, exit code (-?\d+)')
    for path in sorted(glob.glob(os.path.join(log_dir, '**', 'rostest-*.log'), recursive=True)):
        with open(path, errors='replace') as f:
            for line in f:
                m = died.search(line)
                if m:
                    code = int(m.group(2))
                    yield os.path.relpath(path, log_dir), m.group(1), code


def main():
    results = sys.argv[1]
    per_test = int(sys.argv[2]) if len(sys.argv) > 2 else 12
    found = list(failures(results))
    for name, case, lines in found:
        print('FAILED %s: %s' % (name, case))
        for line in lines[:per_test]:
            print('    ' + line[:300])
        if len(lines) > per_test:
            print('    ... (%d more lines)' % (len(lines) - per_test))
    if not found:
        print('no failed test case in %s' % results)
    if len(sys.argv) > 3:
        died = list(deaths(sys.argv[3]))
        for log, process, code in died[:20]:
            signal = ' (signal %d%s)' % (-code, ', a crash' if -code in (6, 11) else '') if code < 0 else ''
            print('DIED %s: %s exit code %d%s' % (log, process, code, signal))
        if len(died) > 20:
            print('... (%d more processes died)' % (len(died) - 20))


if __name__ == '__main__':
    main()
