"""test_python.py BAGNOLD SOURCE — python/bagnold_results reads a results
directory into pandas frames as bagnold's tables hold them: a tagged and an
untagged sweep with and without friction give one row per point, the
untagged tag "" (not NaN), the frictionless friction_mu 0 (not NaN, so that
groupby keeps it), N an integer, and the same numbers as `bagnold table`
(fresh=True), to the last digit; a directory without tables says so.
Exit 77 (skipped) without pandas (python3-pandas)."""
import os
import subprocess
import sys
import tempfile

try:
    import pandas  # noqa: F401
except ImportError as e:
    print("skipped: %s" % e)
    sys.exit(77)

bagnold, source = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(source, "python"))
import bagnold_results as br  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, done  # noqa: E402


with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "r")
    r = subprocess.run([bagnold, "run", "--quiet", "-e", '''
        local protocol = require "bagnold.protocol"
        local base = {N = 64, phi = {0.76, 0.8}, rates = {1e-2}, strain = 0.2, out = arg[1],
                      measure = {every = 0.01}, overwrite = true}
        protocol.sweep(base)
        protocol.sweep(setmetatable({friction = {mu = 0.5}, tag = "rough"}, {__index = base}))
        ''', out], capture_output=True, text=True)
    check(r.returncode == 0, "the sweeps: " + r.stderr[-300:])
    points = br.points(out)
    check(len(points) == 4, "four points, got %d" % len(points))
    check(set(points["tag"]) == {"", "rough"}, "the tags, '' for none: %s" % set(points["tag"]))
    check(sorted(points["friction_mu"]) == [0, 0, 0.5, 0.5], "friction_mu 0 where frictionless")
    check(points.groupby("friction_mu").size().to_dict() == {0.0: 2, 0.5: 2}, "groupby keeps mu 0")
    check(str(points["N"].dtype).startswith("int"), "N an integer: %s" % points["N"].dtype)
    fresh = br.points(out, fresh=True, bagnold=bagnold)
    check(fresh.equals(points), "the same frame as bagnold table's, to the last digit")
    runs = br.runs(out)
    check(len(runs) == 4 and "name" in runs.columns, "a row per run")
    try:
        br.points(tmp)
        check(False, "a directory without tables was read")
    except FileNotFoundError as e:
        check("no summary.csv" in str(e), "the missing table said: %s" % e)
done()
