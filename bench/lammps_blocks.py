#!/usr/bin/env python3
"""lammps_blocks.py FILE [LABEL] — the means of p, sigma and Z in a LAMMPS
fix ave/time file (columns: step, p, sigma, Z; bench/*_lammps.in write it),
with errors from 20 blocks, and mu = sigma/p block by block; printed as
bagnold's side of the comparison prints them (bench/friction_compare.sh,
bench/cohesion_compare.sh)."""
import math
import sys

rows = [list(map(float, l.split()[1:])) for l in open(sys.argv[1]) if not l.startswith("#")]
rows = rows[1:]  # the first sample is the warm-up's last step
label = sys.argv[2] if len(sys.argv) > 2 else "LAMMPS"
nb = 20
n = len(rows) // nb


def block(values):
    means = [sum(values[b * n:(b + 1) * n]) / n for b in range(nb)]
    m = sum(means) / nb
    return m, math.sqrt(sum((x - m) ** 2 for x in means) / (nb - 1) / nb), means


(p, dp, bp), (s, ds, bs), (z, dz, _) = (block([r[c] for r in rows]) for c in range(3))
mus = [b / a for a, b in zip(bp, bs)]
mu = sum(mus) / nb
dmu = math.sqrt(sum((x - mu) ** 2 for x in mus) / (nb - 1) / nb)
print("%-8s p = %.5e +- %.1e  sigma = %.5e +- %.1e  Z = %.4f +- %.4f  "
      "(mu = sigma/p = %.4f +- %.4f)" % (label, p, dp, s, ds, z, dz, mu, dmu))
