#!/usr/bin/env python3
"""to_gsd.py TRAJECTORY.h5 OUT.gsd [GROUP] — a bagnold H5MD trajectory
(measure{dump = ...}; also a snapshot or a run file's state) as a GSD file
that HOOMD-blue, OVITO and freud read, through the GSD Python module
(Debian: python3-gsd; python3-h5py).

Each frame: the disks' positions, velocities, diameters, masses and
types (by size: "small", "big" and a mixture's "size2", ...; a continuous
polydispersity's disks are all "disk"), in the paper's units (d_s, m_0,
tau_e); with friction their moments of inertia (m d^2 / 8 about z, a
disk's) and angular momenta (HOOMD's quaternion form, 2 q (0, I w) with
the orientation q the identity: bagnold does not track angles); and the
box, 2D (dimensions = 2, Lz = 1). The Lees-Edwards offset is the box's
tilt: xy = offset / L taken into [-1/2, 1/2), the same images; each
disk is moved by a multiple of L along x into that tilted box, an image
of itself. Velocities are the disks' own, the affine flow included."""
import sys

import h5py
import numpy
import gsd
import gsd.hoomd

# gsd 2 (Debian 12) names a frame Snapshot and its modes "wb"; gsd 3 Frame, "w"
Frame = getattr(gsd.hoomd, "Frame", None) or gsd.hoomd.Snapshot
WRITE = "wb" if int(gsd.__version__.split(".")[0]) < 3 else "w"


MAX_DEPTH = 32        # a bagnold file nests 5 deep
MAX_LINKS = 100000    # and holds some hundred links, as bagnold's own reader allows
MAX_EXPANSION = 256   # declared bytes per byte stored, as bagnold's own reader allows


def refuse(path, why):
    sys.exit("to_gsd.py: %s: %s: refused" % (path, why))


def check_file(path, f):
    """What bagnold's reader refuses, refused here before a byte is read:
    links to other files and datasets whose data lie elsewhere (a FIFO
    there blocks for ever), datasets declared far beyond what the file
    stores (a 149 GiB one ended in MemoryError), and nesting no bagnold
    file has."""
    seen, links = set(), [0]

    def walk(g, where, depth):
        if depth > MAX_DEPTH:
            refuse(path, "groups nested deeper than bagnold writes (at %s)" % where)
        for name in g:
            link = g.get(name, getlink=True)
            at = where.rstrip("/") + "/" + name
            links[0] += 1
            if links[0] > MAX_LINKS:
                refuse(path, "more objects than bagnold writes")
            if isinstance(link, h5py.SoftLink):
                continue  # a name for an object inside the file, checked where it is
            if not isinstance(link, h5py.HardLink):
                refuse(path, "%s links to another file, which to_gsd.py does not follow" % at)
            obj = g.get(name)
            address = h5py.h5o.get_info(obj.id).addr
            if address in seen:  # an object with two names is checked once
                continue
            seen.add(address)
            if isinstance(obj, h5py.Group):
                walk(obj, at, depth + 1)
            elif isinstance(obj, h5py.Dataset):
                if obj.is_virtual or obj.external:
                    refuse(path, "dataset %s keeps its data elsewhere" % at)
                declared = obj.size * obj.dtype.itemsize
                stored = obj.id.get_storage_size()
                layout = obj.id.get_create_plist().get_layout()
                if layout != h5py.h5d.COMPACT and declared > MAX_EXPANSION * stored + 4096:
                    refuse(path, "dataset %s declares %d bytes, the file stores %d"
                           % (at, declared, stored))
    walk(f, "/", 1)


TYPES = ["small", "big"]


def read(path, group=None):
    """The trajectory's arrays, checked (before any output is made)."""
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        refuse(path, "not an HDF5 file bagnold wrote (%s)" % e)
    with f:
        check_file(path, f)
        groups = list(f["particles"])
        if group is None:
            if len(groups) != 1:
                sys.exit("to_gsd.py: %s holds the particle groups %s: name one" % (path, groups))
            group = groups[0]
        g = f["particles"][group]
        L = float(g["box/edges"][0])
        pos, vel = g["position/value"][()], g["velocity/value"][()]
        if pos.ndim == 2:  # a snapshot: one frame
            pos, vel = pos[None], vel[None]
        le = g["box/lees_edwards_offset"]
        offsets = le["value"][()] if isinstance(le, h5py.Group) else numpy.array([le[()]])
        steps = le["step"][()] if isinstance(le, h5py.Group) else numpy.zeros(1, dtype=int)
        species = g["species"][()]
        diameter, mass = g["diameter"][()], g["mass"][()]
        types = types_of(species, diameter)
        bad = numpy.flatnonzero((species < 0) | (species >= len(types)))
        if bad.size:
            refuse(path, "disk %d has species %s, where GSD's types are %s"
                   % (bad[0], species.flat[bad[0]],
                      ", ".join("%s (%d)" % (t, k) for k, t in enumerate(types))))
        species = species.astype(numpy.uint32)
        spin = None
        if "spin" in g:  # friction: the angular velocities
            spin = g["spin/value"][()]
            if spin.ndim == 1:
                spin = spin[None]
    return L, pos, vel, offsets, steps, species, diameter, mass, types, spin


def types_of(species, diameter):
    """The types by size: small, big, then size2, ... for each further size
    of a discrete mixture (species is the size's rank); a polydispersity's
    disks, all of species 0 and many sizes, are one type, disk."""
    sizes = len(numpy.unique(diameter))
    if sizes > 1 and numpy.all(species == 0):
        return ["disk"]
    return (TYPES + ["size%d" % k for k in range(2, sizes)])[:max(sizes, 2)]


def frames_of(data):
    L, pos, vel, offsets, steps, species, diameter, mass, types, spin = data
    for k in range(len(pos)):
        xy = (offsets[k] / L + 0.5) % 1.0 - 0.5
        x, y = pos[k][:, 0], pos[k][:, 1]
        x = x - L * numpy.floor((x - xy * y) / L + 0.5)  # into the tilted box
        frame = Frame()
        frame.configuration.step = int(steps[k])
        frame.configuration.dimensions = 2
        frame.configuration.box = [L, L, 1.0, xy, 0.0, 0.0]
        n = len(x)
        frame.particles.N = n
        frame.particles.types = types
        frame.particles.typeid = species
        frame.particles.position = numpy.column_stack([x, y, numpy.zeros(n)]).astype(numpy.float32)
        frame.particles.velocity = numpy.column_stack([vel[k], numpy.zeros(n)]).astype(numpy.float32)
        frame.particles.diameter = diameter.astype(numpy.float32)
        frame.particles.mass = mass.astype(numpy.float32)
        if spin is not None:
            inertia = mass * diameter ** 2 / 8  # m r^2 / 2
            frame.particles.moment_inertia = numpy.column_stack(
                [numpy.zeros(n), numpy.zeros(n), inertia]).astype(numpy.float32)
            frame.particles.angmom = numpy.column_stack(
                [numpy.zeros((n, 3)), 2 * inertia * spin[k]]).astype(numpy.float32)
        yield frame


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__.split("\n\n")[0])
    data = read(sys.argv[1], sys.argv[3] if len(sys.argv) == 4 else None)
    n = 0
    with gsd.hoomd.open(sys.argv[2], WRITE) as out:
        for frame in frames_of(data):
            out.append(frame)
            n += 1
    print("%s: %d frame%s written" % (sys.argv[2], n, "" if n == 1 else "s"))


if __name__ == "__main__":
    main()
