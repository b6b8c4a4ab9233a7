#!/usr/bin/env python3
"""from_gsd.py IN.gsd OUT.xyz [FRAME] — a frame of a GSD file (HOOMD-blue's;
the last by default, FRAME counting from 0) as the extended XYZ that
bagnold.configuration reads, to start a system from it:

    bagnold.system{configuration = require("bagnold.configuration").read("OUT.xyz"),
                   Q = 1, rate = 1e-3}

through the GSD Python module (Debian: python3-gsd). The box must be 2D
and square; its tilt xy becomes the Lees-Edwards offset xy * L. The
diameters are the GSD's (1 where it has none), the velocities its own,
and the positions move from HOOMD's centred box to XYZ's cell at the
origin, each into the tilted cell as an image of itself."""
import sys

import gsd
import gsd.hoomd
import numpy

READ = "rb" if int(gsd.__version__.split(".")[0]) < 3 else "r"


def main(args):
    if len(args) not in (2, 3):
        sys.exit(__doc__.strip().splitlines()[0])
    path, out = args[0], args[1]
    with gsd.hoomd.open(path, READ) as t:
        if len(t) == 0:
            sys.exit("from_gsd.py: %s holds no frame" % path)
        k = int(args[2]) if len(args) == 3 else len(t) - 1
        if not 0 <= k < len(t):
            sys.exit("from_gsd.py: %s has %d frames, not frame %d" % (path, len(t), k))
        f = t[k]
    Lx, Ly, _, xy = (float(v) for v in f.configuration.box[:4])
    if f.configuration.dimensions != 2 or abs(Lx - Ly) > 1e-6 * Lx:
        sys.exit("from_gsd.py: %s: frame %d is not a square 2D box (%g by %g, %dD)"
                 % (path, k, Lx, Ly, f.configuration.dimensions))
    L, offset = Lx, xy * Ly
    n = f.particles.N
    pos = numpy.asarray(f.particles.position, dtype=float)[:, :2] + L / 2
    vel = (numpy.asarray(f.particles.velocity, dtype=float)[:, :2]
           if f.particles.velocity is not None else numpy.zeros((n, 2)))
    diam = (numpy.asarray(f.particles.diameter, dtype=float)
            if f.particles.diameter is not None else numpy.ones(n))
    types = list(f.particles.types or ["A"])
    typeid = (numpy.asarray(f.particles.typeid) if f.particles.typeid is not None
              else numpy.zeros(n, dtype=int))
    x, y = pos[:, 0], pos[:, 1]
    x = x - L * numpy.floor((x - offset * y / L) / L)  # into the cell of (L, 0), (offset, L)
    with open(out, "w") as o:
        o.write("%d\n" % n)
        o.write('Lattice="%.17g 0 0 %.17g %.17g 0 0 0 1" '
                'Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1 pbc="T T F" '
                'Source="%s frame %d"\n' % (L, offset, L, path, k))
        for i in range(n):
            o.write("%s %.17g %.17g 0 %.17g %.17g 0 %.17g\n"
                    % (types[typeid[i]], x[i], y[i], vel[i, 0], vel[i, 1], diam[i] / 2))
    print("%s: frame %d of %s, %d disks" % (out, k, path, n))


if __name__ == "__main__":
    main(sys.argv[1:])
