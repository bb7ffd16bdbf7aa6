"""A JUnit result file, for catkin_test_results to judge a check written in Python (the suite's checks
outside gtest and rostest: the tree's rules, the NMEA corpus, the rviz screenshots, the benchmark).
Not Debian's python3-junit.xml: its files put the suite under a <testsuites> root that repeats the
totals, and catkin_test_results adds the root's totals to the suite's, counting every test twice."""
import os
import re
from xml.sax.saxutils import escape, quoteattr


def write(path, suite, cases):
    """cases: (name, seconds, failure), failure None for a pass or (message, text). XML 1.0 has no place
    for control characters (roslaunch colours its output): they are left out of the text."""
    failures = sum(1 for _, _, failure in cases if failure)
    total = sum(seconds for _, seconds, _ in cases)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, 'w') as f:
        f.write('<?xml version="1.0" encoding="utf-8"?>\n<testsuite name=%s tests="%d" errors="0" failures="%d" '
                'time="%.2f">\n' % (quoteattr(suite), len(cases), failures, total))
        for name, seconds, failure in cases:
            body = ''
            if failure:
                text = re.sub(r'[\x00-\x08\x0b\x0c\x0e-\x1f]', '', failure[1])
                body = '<failure message=%s>%s</failure>' % (quoteattr(failure[0]), escape(text))
            f.write('  <testcase classname=%s name=%s time="%.3f">%s</testcase>\n'
                    % (quoteattr(suite), quoteattr(name), seconds, body))
        f.write('</testsuite>\n')
