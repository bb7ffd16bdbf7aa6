"""The main of the scenario unit tests (python3 unittest, no master): runs a module's TestCase classes and
writes one JUnit testcase per test (scripts/junit_file.py) for catkin_test_results."""
import argparse
import os
import sys
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "src"))  # romeo.scenario from this tree, ROS-free
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))


def main(suite, classes, doc):
    import junit_file
    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("--junit")
    args = ap.parse_args()
    cases = []
    for cls in classes:
        for name in unittest.defaultTestLoader.getTestCaseNames(cls):
            t0 = time.monotonic()
            result = unittest.TestResult()
            cls(name).run(result)
            problems = result.failures + result.errors
            failure = (problems[0][1].splitlines()[-1], problems[0][1]) if problems else None
            cases.append(("%s.%s" % (cls.__name__, name), time.monotonic() - t0, failure))
            print("%s.%s: %s" % (cls.__name__, name, "ok" if not problems else "FAILED\n" + problems[0][1]))
    if args.junit:
        junit_file.write(args.junit, suite, cases)
    return 1 if any(c[2] for c in cases) else 0
