"""The runner's JUnit XML: a testsuite per scenario, a testcase per (seed, criterion). A case fails when its
verdict is not the expected one (without `expect`: when the criterion failed), with the criterion's message;
a criterion expected to fail that fails passes, its message in <system-out>. catkin_test_results reads only
the totals of each <testsuite> (and of a <testsuites> root, added to its suites'): so one scenario is a
<testsuite> root, several go under a <testsuites> root that carries no totals, each counted once; rostest's
reader (rosunit.junitxml) reads the same files. scripts/junit_file.py writes the same format for the suite's
own checks; it is not part of the installed package, which is why this writer is its own."""
import os
import re
from xml.sax.saxutils import escape, quoteattr

_CONTROL = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f]")


class Case:
    """name; seconds; failure: None (passed) or the message; out: text for <system-out> (or None)."""

    def __init__(self, name, seconds=0.0, failure=None, out=None):
        self.name, self.seconds, self.failure, self.out = name, seconds, failure, out


def cases(results_by_seed, expected_failures=(), seconds_by_seed=None):
    """[Case] of {seed: [criteria.Result]}: one per (seed, criterion), named `seed_<seed>.<criterion>`; a
    case fails when the verdict differs from the expectation (expected_failures: criteria that should fail)."""
    out = []
    for seed in sorted(results_by_seed):
        results = results_by_seed[seed]
        share = (seconds_by_seed or {}).get(seed, 0.0) / max(1, len(results))
        for r in results:
            expect_fail = r.name in expected_failures
            name = "seed_%d.%s" % (seed, r.name)
            if r.passed == (not expect_fail):
                out.append(Case(name, share, None, r.message))
            elif expect_fail:
                out.append(Case(name, share, "expected to fail, passed: " + r.message))
            else:
                out.append(Case(name, share, r.message))
    return out


def _suite(name, suite_cases, indent):
    failures = sum(1 for c in suite_cases if c.failure)
    lines = ['%s<testsuite name=%s tests="%d" errors="0" failures="%d" time="%.3f">'
             % (indent, quoteattr(name), len(suite_cases), failures, sum(c.seconds for c in suite_cases))]
    for c in suite_cases:
        body = ""
        if c.failure:
            text = _CONTROL.sub("", c.failure)
            body += "<failure message=%s>%s</failure>" % (quoteattr(text), escape(text))
        if c.out:
            body += "<system-out>%s</system-out>" % escape(_CONTROL.sub("", c.out))
        lines.append('%s  <testcase classname=%s name=%s time="%.3f">%s</testcase>'
                     % (indent, quoteattr(name), quoteattr(c.name), c.seconds, body))
    lines.append("%s</testsuite>" % indent)
    return lines


def write(path, suites):
    """Writes the JUnit file: suites = [(suite name, [Case])]."""
    lines = ['<?xml version="1.0" encoding="utf-8"?>']
    if len(suites) == 1:
        lines += _suite(suites[0][0], suites[0][1], "")
    else:
        lines.append("<testsuites>")
        for name, suite_cases in suites:
            lines += _suite(name, suite_cases, "  ")
        lines.append("</testsuites>")
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(path + ".tmp", path)
