"""test_lammps.py BAGNOLD — a data file that LAMMPS itself wrote, read by
bagnold.configuration: LAMMPS (Debian's lammps) makes 2D disks of
diameters 1 and 1.4 at random in a tilted square box (xy = 2, a
Lees-Edwards cell at strain 0.1), gives them velocities, and writes them
twice: `write_data` (atom_style sphere, what bagnold reads) and a dump of
id, diameter, position and velocity at 17 digits (the truth). bagnold must
read the box side, the strain and every disk's diameter, position (moved to
its frame: origin at the box's middle) and velocity to the last digit, and
start a system from it whose N and phi are the file's. Exit 77 (skipped)
without lmp (lammps)."""
import math
import os
import shutil
import subprocess
import sys
import tempfile

if not shutil.which("lmp"):
    print("skipped: no lmp (Debian's lammps)")
    sys.exit(77)

bagnold = sys.argv[1]
L, TILT, N = 12.0, 2.0, 60
INPUT = """
units lj
dimension 2
atom_style sphere
boundary p p p
region box prism 0 {L} 0 {L} -0.5 0.5 {tilt} 0 0
create_box 2 box
create_atoms 1 random {half} 11 NULL
create_atoms 2 random {half} 12 NULL
set type 1 diameter 1.0
set type 2 diameter 1.4
velocity all create 0.01 13 dist gaussian
write_data lammps.data
write_dump all custom truth.txt id diameter x y vx vy modify format float %.17g
""".format(L=L, tilt=TILT, half=N // 2)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, done  # noqa: E402


with tempfile.TemporaryDirectory() as tmp:
    with open(os.path.join(tmp, "in.disks"), "w") as f:
        f.write(INPUT)
    r = subprocess.run(["lmp", "-in", "in.disks", "-log", "none", "-echo", "none"], cwd=tmp,
                       capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout[-2000:], r.stderr[-2000:])
        sys.exit(1)
    truth = {}
    with open(os.path.join(tmp, "truth.txt")) as f:
        lines = f.read().split("ITEM: ATOMS")[1].splitlines()[1:]
    for line in lines:
        w = line.split()
        truth[int(w[0])] = [float(v) for v in w[1:]]
    check(len(truth) == N, "LAMMPS dumped %d atoms, not %d" % (len(truth), N))
    r = subprocess.run([bagnold, "run", "--quiet", "-e", '''
        local configuration = require "bagnold.configuration"
        local c = configuration.read(arg[1])
        print(string.format("box %.17g %.17g %d", c.L, c.strain, #c.x))
        for i = 1, #c.x do
          print(string.format("%.17g %.17g %.17g %.17g %.17g", c.diameter[i], c.x[i], c.y[i],
                              c.vx[i], c.vy[i]))
        end
        local s <close> = bagnold.system{configuration = c, Q = 1, rate = 1e-3}
        print(string.format("system %d %.17g", s.N, s.phi))
        ''', os.path.join(tmp, "lammps.data")], capture_output=True, text=True)
    check(r.returncode == 0, "bagnold read the LAMMPS data file: " + r.stderr[-500:])
    out = r.stdout.splitlines()
    if r.returncode == 0:
        _, side, strain, n = out[0].split()
        check(float(side) == L and int(n) == N, "the box side %s and %s disks" % (side, n))
        check(abs(float(strain) - TILT / L) < 1e-15, "the strain %s, not xy/L" % strain)
        # bagnold's disks are the file's in the order of their ids
        for k, line in enumerate(out[1:N + 1]):
            d, x, y, vx, vy = (float(v) for v in line.split())
            td, tx, ty, tvx, tvy = truth[sorted(truth)[k]]
            check(d == td and vx == tvx and vy == tvy,
                  "disk %d: d, v %s against LAMMPS's %s" % (k + 1, (d, vx, vy), (td, tvx, tvy)))
            # the frame moved by L/2 (xlo = ylo = 0): one rounding at most
            check(abs(x - (tx - L / 2)) <= 1e-15 * L and abs(y - (ty - L / 2)) <= 1e-15 * L,
                  "disk %d at (%r, %r), LAMMPS's (%r, %r) - L/2" % (k + 1, x, y, tx, ty))
        _, n_sys, phi = out[N + 1].split()
        area = sum(math.pi * t[0] ** 2 / 4 for t in truth.values())
        check(int(n_sys) == N and abs(float(phi) - area / L ** 2) < 1e-12,
              "the system: N %s, phi %s against %r" % (n_sys, phi, area / L ** 2))

done("%d disks LAMMPS wrote read to the last digit" % N)
