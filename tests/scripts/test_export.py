"""test_export.py BAGNOLD SOURCE — a trajectory as other programs read it:
the extended XYZ of `bagnold export --elements small=H,big=He` read by
ASE (which refuses the species names "small" and "big"), and the GSD of
scripts/to_gsd.py read back with gsd.hoomd: the frames, the box, its
Lees-Edwards tilt and the disks as the H5MD file holds them. Exit 77
(skipped) without h5py, ASE or gsd (python3-ase, python3-gsd)."""
import os
import subprocess
import sys
import tempfile

try:
    import ase.io
    import gsd.hoomd
    import h5py
    import numpy
except ImportError as e:
    print("skipped: %s" % e)
    sys.exit(77)

bagnold, source = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, done  # noqa: E402


def run(*cmd, quiet=False):
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:  # a reader that blocks (a FIFO) is a failure
        return subprocess.CompletedProcess(cmd, "hung", "", "hung")
    if r.returncode != 0 and not quiet:
        print(r.stdout, r.stderr)
    return r


with tempfile.TemporaryDirectory() as tmp:
    traj = os.path.join(tmp, "traj.h5")
    r = run(bagnold, "run", "--quiet", "-e",
            'bagnold.system{N = 64, phi = 0.8, rate = 1e-3}:measure{strain = 0.04, every = 0.001, '
            'dump = {every = 0.01, file = "%s"}}' % traj)
    check(r.returncode == 0, "the trajectory")
    with h5py.File(traj, "r") as f:
        g = f["particles/all"]
        L = float(g["box/edges"][0])
        species = g["species"][()]
        frames = len(g["position/value"])
        offsets = g["box/lees_edwards_offset/value"][()]
        y_last = g["position/value"][-1][:, 1]

    # ASE reads the XYZ with elements, and refuses it without (why they exist)
    xyz = os.path.join(tmp, "traj.xyz")
    check(run(bagnold, "export", traj, "--xyz", xyz).returncode == 0, "export")
    try:
        ase.io.read(xyz, index=":")
        check(False, "ASE reads species small/big (the mapping would be needless)")
    except Exception:
        pass
    check(run(bagnold, "export", traj, "--xyz", xyz, "--elements", "small=H,big=He").returncode
          == 0, "export --elements")
    atoms = ase.io.read(xyz, index=":")
    check(len(atoms) == frames, "ASE reads every frame")
    symbols = atoms[-1].get_chemical_symbols()
    check(symbols == [("H", "He")[s] for s in species], "the elements by species")
    check(abs(atoms[-1].cell[0][0] - L) < 1e-9 and list(atoms[-1].pbc) == [True, True, False],
          "ASE's cell")
    # and a file ASE itself wrote (extxyz, its own Lattice and Properties)
    # starts a system at those disks: bagnold.configuration reads it
    ase_xyz = os.path.join(tmp, "ase.xyz")
    last = atoms[-1]
    last.arrays["radius"] = numpy.where(numpy.array(species) == 0, 0.5, 0.7)
    ase.io.write(ase_xyz, last, format="extxyz")
    r = run(bagnold, "run", "--quiet", "-e",
            'local c = require("bagnold.configuration").read(arg[1]) '
            'local s = bagnold.system{configuration = c, rate = 1e-3} '
            'io.write(string.format("%d %.12g %s", s.N, s.phi, s.ratio))', ase_xyz)
    check(r.returncode == 0 and r.stdout.split()[0] == str(len(species))
          and abs(float(r.stdout.split()[1]) - 0.8) < 1e-9 and r.stdout.split()[2] == "1.4",
          "a system from ASE's extxyz: %s %s" % (r.stdout, r.stderr[-300:]))
    r = run(bagnold, "export", traj, "--xyz", xyz, "--elements", "small=H")
    check(r.returncode != 0 and "two species" in r.stderr, "a half mapping is refused")

    # the LAMMPS data file of the last frame, read as read_data does: the
    # counts, the box and its tilt, each disk's mass from its density as
    # 4/3 pi r^3 rho (the paper's pi d^2 / 2), inside the tilted cell, at
    # the y and velocity the trajectory holds
    data = os.path.join(tmp, "last.data")
    check(run(bagnold, "export", traj, "--lammps", data).returncode == 0, "export --lammps")
    with h5py.File(traj, "r") as f:
        g = f["particles/all"]
        v_last = g["velocity/value"][-1]
        d = g["diameter"][()]
    lines = open(data).read().split("\n")
    check("%d atoms" % len(species) in lines and "2 atom types" in lines, "LAMMPS: the counts")
    box = [l.split() for l in lines if l.endswith(("xlo xhi", "ylo yhi", "xy xz yz"))]
    Lx, Ly, tilt = float(box[0][1]), float(box[1][1]), float(box[2][0])
    check(abs(Lx - L) < 1e-9 and abs(Ly - L) < 1e-9, "LAMMPS: the box")
    check(abs(tilt) <= L / 2 and abs(((tilt - offsets[-1]) / L + 0.5) % 1.0 - 0.5) < 1e-9,
          "LAMMPS: the tilt is the offset, within half the box")
    start = lines.index("Atoms # sphere") + 2
    atoms_rows = [l.split() for l in lines[start:start + len(species)]]
    vstart = lines.index("Velocities") + 2
    vel_rows = [l.split() for l in lines[vstart:vstart + len(species)]]
    ok_mass = ok_cell = ok_y = ok_v = ok_type = True
    for i, (a, vr) in enumerate(zip(atoms_rows, vel_rows)):
        diam, rho, x, y = float(a[2]), float(a[3]), float(a[4]), float(a[5])
        mass = rho * 4 / 3 * numpy.pi * (diam / 2) ** 3
        ok_mass &= abs(mass - numpy.pi * d[i] ** 2 / 2) < 1e-12 and diam == d[i]
        ok_type &= int(a[1]) == species[i] + 1
        s = x - tilt * y / L
        ok_cell &= -1e-9 <= s < L + 1e-9 and 0 <= y < L
        ok_y &= abs(y - (y_last[i] + L / 2)) < 1e-9
        ok_v &= abs(float(vr[1]) - v_last[i][0]) < 1e-12 and abs(float(vr[2]) - v_last[i][1]) < 1e-12
    check(ok_mass, "LAMMPS: the masses read_data makes are the paper's")
    check(ok_type, "LAMMPS: a type per size class")
    check(ok_cell and ok_y, "LAMMPS: every disk in the tilted cell, at its y")
    check(ok_v, "LAMMPS: the velocities")
    r = run(bagnold, "export", traj, "--lammps", data, "--elements", "small=H,big=He", quiet=True)
    check(r.returncode != 0 and "goes with --xyz" in r.stderr, "--elements is the XYZ's")

    # GSD through scripts/to_gsd.py, read back by gsd.hoomd
    out = os.path.join(tmp, "traj.gsd")
    r = run("/usr/bin/python3", os.path.join(source, "scripts", "to_gsd.py"), traj, out)
    check(r.returncode == 0, "to_gsd.py")
    mode = "rb" if int(gsd.__version__.split(".")[0]) < 3 else "r"
    with gsd.hoomd.open(out, mode) as t:
        check(len(t) == frames, "every frame in the GSD")
        last = t[len(t) - 1]
        box = last.configuration.box
        check(abs(box[0] - L) < 1e-4 and abs(box[1] - L) < 1e-4, "the GSD box")
        xy = (offsets[-1] / L + 0.5) % 1.0 - 0.5
        check(abs(box[3] - xy) < 1e-6, "the tilt is the Lees-Edwards offset / L")
        check(last.configuration.dimensions == 2, "2D")
        check(list(last.particles.typeid) == list(species), "types by species")
        check(list(last.particles.types) == ["small", "big"], "type names")
        check(numpy.allclose(last.particles.position[:, 1], y_last, atol=1e-4), "y as stored")
        x, y = last.particles.position[:, 0], last.particles.position[:, 1]
        s = x - box[3] * y
        check(numpy.all(s >= -L / 2 - 1e-3) and numpy.all(s < L / 2 + 1e-3),
              "every disk in the tilted box")

    # and back: scripts/from_gsd.py writes the XYZ that bagnold.configuration
    # reads, a system starts from it at the trajectory's last disks (to the
    # GSD's float32)
    back = os.path.join(tmp, "back.xyz")
    r = run("/usr/bin/python3", os.path.join(source, "scripts", "from_gsd.py"), out, back)
    check(r.returncode == 0, "from_gsd.py")
    r = run(bagnold, "run", "--quiet", "-e",
            'local c = require("bagnold.configuration").read(arg[1]) '
            'local s = bagnold.system{configuration = c, rate = 1e-3} '
            'io.write(string.format("%d %.9g %.9g", s.N, s.L, s.phi))', back)
    n_back, L_back, phi_back = (r.stdout.split() + ["0", "0", "0"])[:3]
    check(r.returncode == 0 and int(n_back) == len(species) and abs(float(L_back) - L) < 1e-4
          and abs(float(phi_back) - 0.8) < 1e-5, "a system from the GSD: %s %s" % (r.stdout, r.stderr))

    # friction's spins: in the trajectory, the XYZ (omega) and the GSD
    # (moment_inertia m d^2 / 8 about z, angmom 2 I w); a polydispersity's
    # disks are one type, "disk" (they were all "small")
    rough = os.path.join(tmp, "rough.h5")
    r = run(bagnold, "run", "--quiet", "-e",
            'bagnold.system{N = 64, phi = 0.8, rate = 1e-2, friction = {mu = 0.5}}:measure{'
            'strain = 0.1, every = 0.01, dump = {every = 0.05, file = "%s"}}' % rough)
    check(r.returncode == 0, "a frictional trajectory")
    with h5py.File(rough, "r") as f:
        g = f["particles/all"]
        spin = g["spin/value"][-1]
        m, d = g["mass"][()], g["diameter"][()]
    check(numpy.any(spin != 0), "the trajectory holds the spins")
    rough_xyz = os.path.join(tmp, "rough.xyz")
    check(run(bagnold, "export", rough, "--xyz", rough_xyz).returncode == 0, "export of spins")
    last = open(rough_xyz).read().split("\n")
    header = [l for l in last if l.startswith("Lattice")][-1]
    check(":omega:R:1" in header, "the XYZ says omega")
    rough_data = os.path.join(tmp, "rough.data")
    check(run(bagnold, "export", rough, "--lammps", rough_data).returncode == 0, "--lammps of spins")
    text = open(rough_data).read().split("\n")
    vstart = text.index("Velocities") + 2
    wz = [float(l.split()[6]) for l in text[vstart:vstart + len(spin)]]
    check(numpy.allclose(wz, spin, rtol=0, atol=1e-15), "LAMMPS' wz, the spins")
    rough_gsd = os.path.join(tmp, "rough.gsd")
    check(run("/usr/bin/python3", os.path.join(source, "scripts", "to_gsd.py"), rough,
              rough_gsd).returncode == 0, "to_gsd.py of spins")
    with gsd.hoomd.open(rough_gsd, mode) as t:
        p = t[len(t) - 1].particles
        inertia = m * d ** 2 / 8
        check(numpy.allclose(p.moment_inertia[:, 2], inertia, rtol=1e-6)
              and numpy.all(p.moment_inertia[:, :2] == 0), "GSD's moment_inertia")
        check(numpy.allclose(p.angmom[:, 3], 2 * inertia * spin, rtol=1e-5, atol=1e-9),
              "GSD's angmom, 2 I w")
    poly = os.path.join(tmp, "poly.h5")
    run(bagnold, "run", "--quiet", "-e", 'bagnold.system{N = 64, phi = 0.8, polydispersity = '
        '{dist = "flat", width = 0.2}}:save("%s", "a")' % poly)
    poly_gsd = os.path.join(tmp, "poly.gsd")
    check(run("/usr/bin/python3", os.path.join(source, "scripts", "to_gsd.py"), poly,
              poly_gsd).returncode == 0, "to_gsd.py of a polydispersity")
    with gsd.hoomd.open(poly_gsd, mode) as t:
        check(list(t[0].particles.types) == ["disk"], "a polydispersity's one type")

    # a trajectory made hostile: to_gsd.py refuses it, saying why, and writes
    # nothing; it hung on a FIFO behind an external link or a virtual
    # dataset, ended in MemoryError on a declared 149 GiB dataset, and wrote
    # species 7 as a typeid GSD has no type for
    fifo = os.path.join(tmp, "fifo")
    os.mkfifo(fifo)
    with h5py.File(os.path.join(tmp, "outside.h5"), "w") as f:
        f["d"] = numpy.ones(64)

    def external(g):
        del g["diameter"]
        g["diameter"] = h5py.ExternalLink(fifo, "/d")

    def virtual(g):
        layout = h5py.VirtualLayout(shape=(64,), dtype="f8")
        layout[:] = h5py.VirtualSource(fifo, "d", shape=(64,))
        del g["diameter"]
        g.create_virtual_dataset("diameter", layout)

    def huge(g):
        del g["diameter"]
        g.create_dataset("diameter", shape=(20 << 30,), dtype="f8", chunks=(1 << 20,))

    def species7(g):
        v = g["species"][()]
        v[3] = 7
        g["species"][...] = v

    for name, spoil, said in (("external link", external, "links to another file"),
                              ("virtual dataset", virtual, "keeps its data elsewhere"),
                              ("149 GiB declared", huge, "declares"),
                              ("species 7", species7, "has species 7")):
        bad = os.path.join(tmp, "bad.h5")
        with open(traj, "rb") as a, open(bad, "wb") as b:
            b.write(a.read())
        with h5py.File(bad, "r+") as f:
            spoil(f["particles/all"])
        gsd_out = os.path.join(tmp, "bad.gsd")
        r = run("/usr/bin/python3", os.path.join(source, "scripts", "to_gsd.py"), bad, gsd_out,
                quiet=True)
        check(r.returncode == 1 and said in r.stderr and "Traceback" not in r.stderr,
              "to_gsd.py, %s: rc %s: %s" % (name, r.returncode, r.stderr[-300:]))
        check(not os.path.exists(gsd_out), "to_gsd.py, %s: a GSD was written" % name)
done()
