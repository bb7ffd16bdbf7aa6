#!/usr/bin/env python3
"""The Python client helper's input gate (romeo.lockstep.InputGate), without a master: what a node is handed,
and when, depends on the clock's announcements and the messages' numbers and stamps, never on the order in
which they arrived; a lost message stops the node (test_input_gate.cpp checks the C++ helper's the same way).
Usage: test_lockstep_gate.py [--junit FILE]."""
import argparse
import os
import random
import sys
import time
import unittest

from romeo.lockstep import InputGate

HERE = os.path.dirname(os.path.abspath(__file__))


def messages():
    """Three steps (1.0, 1.1, 1.2 s) of a 10 Hz scan (input 0), a 50 Hz gyro (1), a 5 Hz fix (2)."""
    m = [(0, k, 1000000000 + 100000000 * k) for k in range(3)]
    m += [(1, k, 1000000000 + 20000000 * k) for k in range(11)]
    return m + [(2, 0, 1000000000), (2, 1, 1200000000)]


def feed(arrival, announce_first):
    seen = []
    gate = InputGate(3, lambda i, msg: seen.append(msg), lambda t: seen.append("step %.1f" % t))

    def announce():
        gate.announce(1.0, [0, 0, 0])
        gate.announce(1.1, [1, 5, 0])
        gate.announce(1.2, [2, 10, 1])
    if announce_first:
        announce()
    for i, seq, stamp in arrival:
        gate.take(i, seq, stamp, "%d/%d" % (i, seq))
    if not announce_first:
        announce()
    assert gate.gaps == 0
    return seen


class Gate(unittest.TestCase):
    def test_hands_over_by_stamp_and_input_whatever_the_arrival(self):
        expected = feed(messages(), True)
        self.assertEqual(expected[:11], ["0/0", "1/0", "2/0", "step 1.0", "1/1", "1/2", "1/3", "1/4", "0/1", "1/5",
                                         "step 1.1"])
        self.assertEqual(sum(1 for s in expected if s.startswith("step")), 3)
        rng = random.Random(21)
        for r in range(200):
            arrival = messages()
            rng.shuffle(arrival)
            # Each input's own messages back in seq order, in the places its messages took (one link each).
            for i in range(3):
                places = [k for k, m in enumerate(arrival) if m[0] == i]
                for k, m in zip(places, sorted(arrival[k] for k in places)):
                    arrival[k] = m
            self.assertEqual(feed(arrival, r % 2 == 0), expected, "round %d" % r)

    def test_waits_for_everything_announced_and_stops_at_a_lost_message(self):
        seen, lost = [], []
        gate = InputGate(2, lambda i, msg: seen.append(msg), lambda t: seen.append("step %.1f" % t),
                         lambda i, seq, last: lost.append((i, last, seq)))
        gate.announce(1.0, [1, -1])
        gate.take(0, 0, 1000000000, "0/0")
        self.assertEqual(seen, [])
        gate.take(1, 0, 1020000000, "1/0")
        gate.take(0, 1, 1000000000, "0/1")
        self.assertEqual(seen, ["0/0", "0/1", "step 1.0"])
        gate.take(0, 4, 1100000000, "0/4")
        self.assertEqual((gate.gaps, lost), (2, [(0, 1, 4)]))
        gate.announce(1.1, [3, 0])
        gate.take(1, 1, 1040000000, "1/1")
        self.assertEqual(seen, ["0/0", "0/1", "step 1.0"])

    def test_a_restart_drops_the_old_run_held_or_late(self):
        # The clock's reset (LockstepInputs.restart): the old run ended with seq 3 of input 0 and 1 of input 1;
        # 2 and 3 of input 0 were never announced (held), and 1 of input 1 is still on its way.
        seen = []
        gate = InputGate(2, lambda i, msg: seen.append(msg), lambda t: seen.append("step %.2f" % t))
        for seq in range(4):
            gate.take(0, seq, 1000000000 + 50000000 * seq, "0/%d" % seq)
        gate.take(1, 0, 1000000000, "1/0")
        gate.announce(1.05, [1, 0])
        gate.announce(1.10, [2, 0])  # not answered: everything up to 2 is in, but the restart comes first
        self.assertEqual(seen, ["0/0", "1/0", "0/1", "step 1.05", "0/2", "step 1.10"])
        del seen[:]
        gate = InputGate(2, lambda i, msg: seen.append(msg), lambda t: seen.append("step %.2f" % t))
        for seq in range(4):
            gate.take(0, seq, 1000000000 + 50000000 * seq, "0/%d" % seq)
        gate.take(1, 0, 1000000000, "1/0")
        gate.announce(1.05, [1, 0])
        gate.announce(1.10, [2, 1])  # waits for input 1's seq 1, which the restart overtakes
        self.assertEqual(seen, ["0/0", "1/0", "0/1", "step 1.05"])
        gate.restart([3, 1])
        gate.take(1, 1, 1100000000, "1/1 old")  # late: the old run's
        gate.take(0, 4, 1000000000, "0/4")      # the new run's, from 1.0 s again
        gate.take(1, 2, 1000000000, "1/2")
        gate.announce(1.0, [4, 2])
        self.assertEqual(seen, ["0/0", "1/0", "0/1", "step 1.05", "0/4", "1/2", "step 1.00"])
        self.assertEqual(gate.gaps, 0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--junit")
    args = ap.parse_args()
    sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
    import junit_file
    cases = []
    for name in unittest.defaultTestLoader.getTestCaseNames(Gate):
        t0 = time.monotonic()
        result = unittest.TestResult()
        Gate(name).run(result)
        problems = result.failures + result.errors
        cases.append((name, time.monotonic() - t0, (problems[0][1].splitlines()[-1], problems[0][1]) if problems else None))
        print("%s: %s" % (name, "ok" if not problems else "FAILED\n" + problems[0][1]))
    if args.junit:
        junit_file.write(args.junit, "romeo.lockstep_gate", cases)
    return 1 if any(c[2] for c in cases) else 0


if __name__ == "__main__":
    sys.exit(main())
