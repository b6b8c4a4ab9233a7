"""checks.py — what the Python tests of tests/scripts share: check(cond,
what) records a failed check and says it, done() prints the count and
exits 1 if any failed (0 otherwise), as ctest reads it."""
import sys

failed = []


def check(cond, what):
    if not cond:
        failed.append(what)
        print("FAILED: " + what)


def done(passed=""):
    print("%d failed" % len(failed) + ("" if failed or not passed else ": " + passed))
    sys.exit(1 if failed else 0)
