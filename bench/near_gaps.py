#!/usr/bin/env python3
"""near_gaps.py STATE.h5 ... — how many pair tests a step could save at most.

Reads a steady state that bagnold_bench cached (--cache DIR) and counts, by
brute force over every pair and its Lees–Edwards images, the pairs a disk
has within each gap of touching. Then the best any scheduling of pair tests
can do with the near list's bound (near.h): a pair at gap g needs no test
for g / delta steps, delta = 2 max|u| dt + (rate dt / 2)(d_max + skin) the
most any pair can close in one step (u: a disk's velocity against the flow,
the acceleration's share neglected), so a step must test the touching pairs
and, on average, min(1, delta / g) of every other. Run by hand; the figures
are in doc/PERFORMANCE.md.
"""
import sys

import h5py
import numpy as np

DT = 0.1  # the paper's step, the bench's
GAPS = [1e-7, 1e-6, 1e-5, 1e-4, 1e-3]

for name in sys.argv[1:]:
    with h5py.File(name, "r") as f:
        p = f["particles/steady"]
        L = p["box/edges"][:]
        offset = p["box/lees_edwards_offset/value"][0]
        rate = p["box/lees_edwards_offset"].attrs["strain_rate"]
        r = p["position/value"][0]
        v = p["velocity/value"][0]
        d = p["diameter"][:]
    N = len(d)
    u = np.hypot(v[:, 0] - rate * r[:, 1], v[:, 1])
    gaps = []
    for i in range(N - 1):
        dx, dy = r[i, 0] - r[i + 1:, 0], r[i, 1] - r[i + 1:, 1]
        n = np.round(dy / L[1])
        dx, dy = dx - n * offset, dy - n * L[1]
        dx -= np.round(dx / L[0]) * L[0]
        g = np.hypot(dx, dy) - 0.5 * (d[i] + d[i + 1:])
        gaps.extend(g[g < 0.02])
    g = np.array(gaps)
    apart = g[g > 0]
    delta = 2 * u.max() * DT + 0.5 * rate * DT * (d.max() + 0.02)
    tests = (g <= 0).sum() + np.minimum(1.0, delta / apart).sum()
    print(name)
    print("  |u| median %.3g, largest %.3g; delta %.3g a step" % (np.median(u), u.max(), delta))
    print("  touching %.3f a disk; apart within " % ((g <= 0).sum() / N)
          + ", ".join("%g: %.3f" % (e, (apart < e).sum() / N) for e in GAPS))
    print("  tests a disk a step at best: %.3f" % (tests / N))
