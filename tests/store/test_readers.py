"""test_readers.py — bagnold's files as h5py and pandas users read them.

Run by test_readers.sh on a results directory with a trajectory and its
extended XYZ export: integers come back as integers, strings as str, every
average and series has its unit, H5MD's step and time are shared, the CSV
tables load in pandas sorted by number, and the XYZ export holds the
trajectory's frames, in the sheared cell, to the last digit.
"""
import glob
import math
import sys

import h5py
import numpy
import pandas

out, xyz = sys.argv[1], sys.argv[2]
failed = 0


def check(cond, what):
    global failed
    if not cond:
        failed += 1
        print("FAILED:", what)


run_file = sorted(glob.glob(out + "/runs/*.h5"))[0]
with h5py.File(run_file, "r") as f:
    (name,) = list(f["runs"])
    run = f["runs"][name]
    check(isinstance(run.attrs["N"], numpy.integer), "N is an integer")
    check(isinstance(run.attrs["seed"], numpy.integer), "seed is an integer")
    check(isinstance(run.attrs["run"], numpy.integer), "run is an integer")
    check(isinstance(run.attrs["phi"], numpy.floating), "phi is a float")
    check(isinstance(run.attrs["bagnold_version"], str), "strings read as str")
    check(run.attrs["bagnold_format"] == 2, "format 2")
    for q, ds in run["averages"].items():
        check(isinstance(ds.attrs["unit"], str), q + " has a unit")
        check(isinstance(ds[()], numpy.floating) and "err" in ds.attrs, q + " value and err")
    check(run["averages/p"].attrs["unit"] == "m_0 tau_e-2", "the unit of p")
    obs = f["observables"][name]
    for field, g in obs.items():
        check(g["step"] == obs["strain/step"] and g["time"] == obs["strain/time"],
              field + ": step and time shared with the strain's")
        check(isinstance(g["value"].attrs["unit"], str), field + " has a unit")
    check(obs["Z/value"].shape == obs["strain/step"].shape, "a value per step")
    check(numpy.all(numpy.diff(obs["strain/step"][()]) > 0), "steps increase")
    check(f["particles"][name]["position/value"].attrs["unit"] == "d_s", "position unit")

summary = pandas.read_csv(out + "/summary.csv")
check(list(summary["Q"]) == sorted(summary["Q"]), "summary.csv sorted by Q, as numbers")
check("Bp" in summary and "Bp_err" in summary, "summary.csv: Bp and its error")
runs = pandas.read_csv(out + "/runs.csv")
check(len(runs) == len(glob.glob(out + "/runs/*.h5")), "runs.csv: a row per run")

# the export against the trajectory it came from
traj_file = sorted(glob.glob(out + "/trajectories/*.h5"))[0]
with h5py.File(traj_file, "r") as f:
    p = f["particles/all"]
    L = p["box/edges"][0]
    pos, vel = p["position/value"][()], p["velocity/value"][()]
    offset, steps = p["box/lees_edwards_offset/value"][()], p["position/step"][()]
    radius = p["diameter"][()] / 2
    species = p["species"][()]
with open(xyz) as f:
    lines = f.read().splitlines()
frames, at = 0, 0
while at < len(lines):
    n = int(lines[at])
    header = lines[at + 1]
    rows = [r.split() for r in lines[at + 2:at + 2 + n]]
    k = frames
    off = offset[k] % L
    lattice = [float(v) for v in header.split('Lattice="')[1].split('"')[0].split()]
    check(lattice == [L, 0, 0, off, L, 0, 0, 0, 1], "frame %d: the sheared cell" % k)
    check("Step=%d" % steps[k] in header and 'pbc="T T F"' in header, "frame %d: step" % k)
    for i, r in enumerate(rows):
        x, y = float(r[1]), float(r[2])
        # the disk itself, or an image of it: the same point modulo the cell
        dy = y - (pos[k, i, 1] + L / 2)
        dx = x - (pos[k, i, 0] + L / 2)
        images = dx / L
        ok = abs(dy) < 1e-12 and abs(images - round(images)) < 1e-12
        ok = ok and 0 <= x - off * y / L < L * (1 + 1e-15)
        ok = ok and float(r[4]) == vel[k, i, 0] and float(r[5]) == vel[k, i, 1]
        ok = ok and float(r[7]) == radius[i] and r[0] == ("big" if species[i] else "small")
        if not ok:
            check(False, "frame %d disk %d: %s" % (k, i, " ".join(r)))
            break
    frames += 1
    at += 2 + n
check(frames == len(steps), "every frame exported (%d of %d)" % (frames, len(steps)))
print("%d failed" % failed)
sys.exit(1 if failed else 0)
