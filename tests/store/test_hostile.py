"""test_hostile.py BAGNOLD — results directories written by someone else.

Each case copies a small clean results directory, makes it hostile the way
a probe did (h5py edits, planted links, odd names), runs the bagnold
command a person would (plot, table, resume, export) and checks that it
did no harm: no command ran, nothing outside the directory changed, no
CSV row split, no attribute shadowed a measurement, no reader hung, and a
bad run was skipped with a warning that names its file and what is wrong.
"""
import os
import shutil
import stat
import subprocess
import sys
import tempfile

try:
    import h5py
    import numpy as np
    import pandas
except ImportError:
    print("SKIPPED: h5py or pandas missing (sh scripts/bootstrap.sh test installs them)")
    sys.exit(77)

BAGNOLD = os.path.abspath(sys.argv[1])
WORK = tempfile.mkdtemp(prefix="bagnold-hostile-")
HANG = 60  # seconds: a reader still busy then is hung (no timing is asserted)
results = []

SWEEP = """
local protocol = require "bagnold.protocol"
local a = bagnold.args{out = "", ratio = 1.4}
protocol.sweep{N = 32, phi = 0.8, Q = {1, 2}, rates = {1e-2}, runs = 2, strain = 0.2,
               ratio = a.ratio, out = a.out, measure = {every = 0.02}}
"""


def run(args, cwd=WORK, env=None):
    try:
        p = subprocess.run([BAGNOLD] + args, cwd=cwd, capture_output=True, text=True,
                           timeout=HANG, env=env)
        return p.returncode, p.stdout + p.stderr
    except subprocess.TimeoutExpired:
        return "hung", ""


def case(name):
    def wrap(f):
        try:
            f()
            results.append((name, None))
        except AssertionError as e:
            results.append((name, str(e) or "assertion"))
        except Exception as e:  # a crash of the test itself is a failure too
            results.append((name, "%s: %s" % (type(e).__name__, e)))
        return f
    return wrap


sweep_path = os.path.join(WORK, "sweep.lua")
with open(sweep_path, "w") as f:
    f.write(SWEEP)
BASE = os.path.join(WORK, "base")
rc, out = run(["run", "--quiet", sweep_path, "out=" + BASE])
assert rc == 0, out
NAMES = sorted(n[:-3] for n in os.listdir(os.path.join(BASE, "runs")))
assert len(NAMES) == 4, NAMES


def fresh(name):
    d = os.path.join(WORK, name)
    shutil.copytree(BASE, d, symlinks=True)
    return d


def group(d, name, mode="r+"):
    f = h5py.File(os.path.join(d, "runs", name + ".h5"), mode)
    return f, f["runs"][name]


def set_attr(d, name, key, value):
    f, g = group(d, name)
    g.attrs[key] = value
    f.close()


def read_runs(d):
    return pandas.read_csv(os.path.join(d, "runs.csv"))


def lua_string(s):
    return '"' + "".join(c if c.isalnum() or c in " ._-/" else "\\%d" % ord(c)
                         for c in s) + '"'


def victim(name):
    """A file outside the directory, which nothing bagnold does may change."""
    path = os.path.join(WORK, name)
    with open(path, "w") as f:
        f.write("precious\n")
    return path


def untouched(path):
    with open(path) as f:
        assert f.read() == "precious\n", "%s, outside the directory, was overwritten" % path


def no_files(*names):
    for n in names:
        assert not os.path.exists(os.path.join(WORK, n)), "%s was made: a command ran" % n


# ---- 1. injection ---------------------------------------------------------

@case("plot: a law's name with backquotes and a newline runs nothing")
def _():
    d = fresh("inject_law")
    set_attr(d, NAMES[0], "dissipation", "`touch pwned1`")
    set_attr(d, NAMES[1], "dissipation", "x\nsystem 'touch pwned2'\n#")
    rc, out = run(["plot", d])
    assert rc == 0, out
    no_files("pwned1", "pwned2")
    assert "dissipation" in out and NAMES[0] in out, "the warning does not name them: " + out


@case("plot: a directory's own name runs nothing")
def _():
    d = fresh("res`touch pwned3`$(touch pwned4)'\"x")
    rc, out = run(["plot", d])
    assert rc == 0, out
    no_files("pwned3", "pwned4")
    assert os.path.getsize(os.path.join(d, "figures", "Bp_el_Q.png")) > 0


@case("plot: a figure's title, label and file from text run nothing")
def _():
    d = os.path.join(WORK, "fig`touch pwned5`")
    os.mkdir(d)
    hostile = "a`touch pwned6`\\\"'\nsystem('touch pwned7')\r@x $(touch pwned8)"
    code = ("local plot = require 'bagnold.plot'\n"
            "local t = %s\n"
            "assert(plot.figure(%s, {name = 'f', title = t, xlabel = t, ylabel = t,\n"
            "  series = {{label = t, x = {1, 2}, y = {1, 2}}}}))\n") % (lua_string(hostile),
                                                                     lua_string(d))
    rc, out = run(["run", "-e", code])
    assert rc == 0, out
    no_files("pwned5", "pwned6", "pwned7", "pwned8")
    with open(os.path.join(d, "f.svg")) as f:
        svg = f.read()
    assert "touch pwned6" in svg, "the title is not drawn as text"



@case("table --write: planted links under the temporary names change nothing outside")
def _():
    d = fresh("links_tmp")
    target = victim("victim1")
    host = os.uname().nodename
    with open("/proc/sys/kernel/ns_last_pid") as f:
        last = int(f.read())
    for pid in range(last + 1, last + 400):
        for table in ("runs.csv", "summary.csv"):
            os.symlink(target, os.path.join(d, "%s.tmp-%s-%d" % (table, host, pid)))
    rc, out = run(["table", d, "--write"])
    assert rc == 0, out
    untouched(target)
    assert not os.path.islink(os.path.join(d, "runs.csv")), "runs.csv is a link"
    assert len(read_runs(d)) == 4


@case("table --write: a table that is a link is refused, its target untouched")
def _():
    d = fresh("links_table")
    target = victim("victim2")
    os.remove(os.path.join(d, "runs.csv"))
    os.symlink(target, os.path.join(d, "runs.csv"))
    rc, out = run(["table", d, "--write"])
    assert rc == 1 and "symbolic link" in out, out
    untouched(target)


@case("plot: a figures folder or figure that is a link writes nothing outside")
def _():
    d = fresh("links_figures")
    outside = os.path.join(WORK, "outside_figures")
    os.mkdir(outside)
    os.symlink(outside, os.path.join(d, "figures"))
    rc, out = run(["plot", d])
    assert rc == 1 and "symbolic link" in out, out
    assert os.listdir(outside) == [], "figures were written through the link"
    d = fresh("links_figure")
    os.mkdir(os.path.join(d, "figures"))
    target = victim("victim3")
    os.symlink(target, os.path.join(d, "figures", "Bp_el_Q.png"))
    rc, out = run(["plot", d])
    assert rc == 0, out
    untouched(target)


@case("resume: a folder of the directory that is a link is refused")
def _():
    d = fresh("links_checkpoints")
    outside = os.path.join(WORK, "outside_checkpoints")
    os.mkdir(outside)
    shutil.rmtree(os.path.join(d, "checkpoints"))
    os.symlink(outside, os.path.join(d, "checkpoints"))
    rc, out = run(["run", "--quiet", "--resume", sweep_path, "out=" + d])
    assert rc == 1 and "symbolic link" in out, out
    assert os.listdir(outside) == []


@case("CSV: a bare CR and a formula in a tag neither split a row nor run")
def _():
    d = fresh("csv")
    for name, tag in zip(NAMES, ["x\ry", "=1+1", "@SUM(A1)", "-2+3"]):
        set_attr(d, name, "tag", tag)
    rc, out = run(["table", d, "--write"])
    assert rc == 0, out
    runs = read_runs(d)
    assert len(runs) == 4, "%d rows from 4 runs" % len(runs)
    tags = sorted(runs["tag"])
    assert tags == sorted(["x\ry", "'=1+1", "'@SUM(A1)", "'-2+3"]), tags
    assert len(pandas.read_csv(os.path.join(d, "summary.csv"))) == 4


# ---- 2. attributes that lie -------------------------------------------------

@case("a string or NaN parameter skips that run, with a warning naming it")
def _():
    bad = [("phi", "x"), ("Q", "x"), ("dt", "x"), ("pressure", "x"), ("rate", np.nan),
           ("phi", np.nan), ("ratio", -1.0), ("N", "x"), ("seed", np.inf)]
    for key, value in bad:
        d = fresh("attr_%s_%s" % (key, value))
        set_attr(d, NAMES[2], key, value)
        for args in (["table", d, "--runs"], ["plot", d]):
            rc, out = run(args)
            assert rc == 0, "%s = %r: %s: %s" % (key, value, args[0], out)
            assert NAMES[2] in out and key in out, "%s = %r: no warning: %s" % (key, value, out)
        rc, out = run(["table", d, "--runs"])
        assert out.count("\nN32") == 3, "%s = %r: not 3 runs left" % (key, value)


@case("an attribute never shadows a measured average or a reader's name")
def _():
    d = fresh("shadow")
    f, g = group(d, NAMES[0], "r")
    measured = float(g["averages/Bp"][()])
    f.close()
    set_attr(d, NAMES[0], "Bp", 1e9)
    set_attr(d, NAMES[0], "err", "x")
    set_attr(d, NAMES[0], "measurement", "x")
    rc, out = run(["table", d, "--write"])
    assert rc == 0, out
    runs = read_runs(d)
    bp = float(runs[runs["name"] == NAMES[0]]["Bp"].iloc[0])
    assert bp == measured, "Bp %r, measured %r" % (bp, measured)
    rc, out = run(["plot", d])
    assert rc == 0, out


@case("a negative error skips the run")
def _():
    d = fresh("negative_err")
    f, g = group(d, NAMES[1])
    g["averages/Bp"].attrs["err"] = -5.0
    f.close()
    rc, out = run(["table", d, "--runs"])
    assert rc == 0 and "negative" in out and out.count("\nN32") == 3, out


@case("format 0 is not said to come from a newer bagnold")
def _():
    d = fresh("format0")
    set_attr(d, NAMES[1], "bagnold_format", np.int64(0))
    rc, out = run(["table", d, "--runs"])
    assert rc == 0 and "format 0" in out and "newer" not in out, out


# ---- links and datasets that hang or swell ----------------------------------

@case("external links and virtual datasets on a FIFO are refused, not followed")
def _():
    for kind in ("external", "virtual", "external storage"):
        d = fresh("fifo_" + kind.replace(" ", "_"))
        fifo = os.path.join(d, "runs", "fifo")
        os.mkfifo(fifo)
        f, g = group(d, NAMES[0])
        if kind == "external":
            g["theta_x"] = h5py.ExternalLink("fifo", "/x")
        elif kind == "virtual":
            layout = h5py.VirtualLayout(shape=(10,), dtype="f8")
            layout[:] = h5py.VirtualSource("fifo", "/x", shape=(10,))
            g.create_virtual_dataset("theta_v", layout)
        else:
            g.create_dataset("theta_e", shape=(10,), dtype="f8", external=[("fifo", 0, 80)])
        f.close()
        os.unlink(fifo)
        os.mkfifo(fifo)
        rc, out = run(["table", d, "--runs"])
        assert rc == 0, "%s: %s" % (kind, out)
        assert NAMES[0] in out and out.count("\nN32") == 3, "%s: %s" % (kind, out)


@case("datasets declared far beyond what the file stores are refused")
def _():
    d = fresh("swollen")
    f, g = group(d, NAMES[0])
    for k in range(40):
        g.create_dataset("big%d" % k, shape=(1 << 27,), dtype="f8")
    f.close()
    assert os.path.getsize(os.path.join(d, "runs", NAMES[0] + ".h5")) < (1 << 22)
    rc, out = run(["table", d, "--runs"])
    assert rc == 0 and "declares" in out and out.count("\nN32") == 3, out


# ---- resume with another model ----------------------------------------------

@case("resume refuses a changed model, and points never mix two")
def _():
    d = fresh("model")
    rc, out = run(["run", "--quiet", "--resume", sweep_path, "out=" + d, "ratio=1.3"])
    assert rc == 1 and "ratio" in out, out
    other = os.path.join(WORK, "model13")
    rc, out = run(["run", "--quiet", sweep_path, "out=" + other, "ratio=1.3"])
    assert rc == 0, out
    mixed = fresh("model_mixed")
    name = NAMES[0]
    os.replace(os.path.join(other, "runs", name + ".h5"), os.path.join(mixed, "runs", name + ".h5"))
    rc, out = run(["table", mixed, "--write"])
    assert rc == 0, out
    summary = pandas.read_csv(os.path.join(mixed, "summary.csv"))
    assert len(summary) == 3 and sorted(summary["ratio"]) == [1.3, 1.4, 1.4], summary


# ---- odd values that must not break a table ---------------------------------

@case("table: a tag of text beside a tag of a number sorts, and nothing breaks")
def _():
    d = fresh("mixed_tags")
    set_attr(d, NAMES[0], "tag", "x")
    set_attr(d, NAMES[1], "tag", 5)
    rc, out = run(["table", d])
    assert rc == 0 and out.count("\n") >= 4, out


@case("a run claiming an oscillation without its drive is skipped, named")
def _():
    d = fresh("oscillate_no_drive")
    set_attr(d, NAMES[0], "kind", "oscillate")
    for args in (["table", d], ["table", d, "--write"], ["plot", d, "-o", os.path.join(d, "f")]):
        rc, out = run(args)
        assert rc == 0 and NAMES[0] in out and "oscillate" in out, out


@case("export refuses a species no size class is, and one --elements cannot name")
def _():
    d = fresh("export_species")
    state = os.path.join(WORK, "species_state.h5")
    rc, out = run(["run", "-e", "bagnold.system{N = 32, phi = 0.8}:save(%s, 's')" % lua_string(state)])
    assert rc == 0, out
    for bad, args, word in ((-1, [], "no size class"), (7, ["--elements", "small=H,big=He"], "--elements")):
        with h5py.File(state, "r+") as f:
            def spoil(name, obj):
                if isinstance(obj, h5py.Dataset) and name.endswith("species"):
                    v = obj[...]
                    v.flat[0] = bad
                    obj[...] = v
            f.visititems(spoil)
        xyz = os.path.join(WORK, "species%d.xyz" % bad)
        rc, out = run(["export", state, "--xyz", xyz] + args)
        assert rc == 1 and word in out, out
        assert not os.path.exists(xyz), "a file was written"


@case("a tag that is not UTF-8 is escaped in runs.csv, which pandas reads")
def _():
    d = fresh("bytes_tag")
    set_attr(d, NAMES[0], "tag", np.bytes_(b"\xff\xfex\x1b[2J"))
    rc, out = run(["table", d, "--write"])
    assert rc == 0, out
    runs = read_runs(d)
    assert len(runs) == 4, runs


@case("a FIFO renamed back and forth over a run file never hangs a reader")
def _():
    import threading
    d = fresh("toctou")
    path = os.path.join(d, "runs", NAMES[0] + ".h5")
    aside, fifo = path + ".aside", os.path.join(d, "fifo")
    os.mkfifo(fifo)
    done = threading.Event()

    def swap():  # the run file and a FIFO take turns at its name
        while not done.is_set():
            os.rename(path, aside)
            os.rename(fifo, path)
            os.rename(path, fifo)
            os.rename(aside, path)
    t = threading.Thread(target=swap)
    t.start()
    try:
        for _ in range(28):  # it hung in 2 of 28 (stat by name, then open by name)
            rc, out = run(["table", d, "--runs"])
            assert rc != "hung", "table --runs hung on a FIFO swapped in"
    finally:
        done.set()
        t.join()


@case("3000 nested groups are refused at once, not walked for minutes")
def _():
    d = fresh("nested")
    f, g = group(d, NAMES[0])
    for _ in range(3000):
        g = g.create_group("a")
    f.close()
    rc, out = run(["table", d, "--runs"])  # HANG s at most; it took 220 s
    assert rc == 0 and NAMES[0] in out and "nested deeper" in out, out[:2000]


@case("a variable-length tag of 20 MB skips its run, as a fixed-length one does")
def _():
    d = fresh("huge_tag")
    big = "x" * (20 << 20)
    f, g = group(d, NAMES[0])
    g.attrs.create("tag", big, dtype=h5py.string_dtype())
    f.close()
    rc, out = run(["table", d, "--write"])
    assert rc == 0 and NAMES[0] in out and "more than 16777216 bytes" in out, out[:2000]
    assert len(out) < 100000, "the message printed the tag: %d bytes" % len(out)
    assert len(read_runs(d)) == 3
    assert os.path.getsize(os.path.join(d, "runs.csv")) < 100000


@case("ESC, OSC and C1 sequences in names and messages never reach the terminal raw")
def _():
    d = fresh("escapes")
    osc = "x\x1b]0;pwned\x07y"
    with open(os.path.join(d, "runs", osc + ".h5"), "w") as f:
        f.write("junk")
    set_attr(d, NAMES[0], "tag", "t\x1b[2J\u009b31m")
    shown = []
    for args in (["table", d], ["table", d, "--write"], ["plot", d, "mu_phi"],
                 ["run", "-e", "error('a\\27]0;pwned\\7b\\194\\155c')"]):
        rc, out = run(args)
        assert rc != "hung", args
        shown.append(out)
    raw = [c for c in "\x1b\x07\x9b" if any(c in o for o in shown)]
    assert not raw, "raw control characters reached the terminal: %r" % raw
    assert "\\x1b]0;pwned\\x07" in shown[0], shown[0]
    assert "a\\x1b]0;pwned\\x07b\\xc2\\x9bc" in shown[3], shown[3]


@case("export never writes over the file it reads")
def _():
    d = fresh("export_self")
    path = os.path.join(d, "runs", NAMES[0] + ".h5")
    with open(path, "rb") as f:
        before = f.read()
    for out_path in (path, os.path.join(d, "runs", ".", NAMES[0] + ".h5")):
        rc, out = run(["export", path, "--xyz", out_path])
        assert rc == 1 and "is the file read" in out, out
    with open(path, "rb") as f:
        assert f.read() == before, "the input was changed"


# ---- links planted where bagnold writes in place ------------------------------

DUMP = """
local protocol = require "bagnold.protocol"
local a = bagnold.args{out = ""}
protocol.sweep{N = 32, phi = 0.8, Q = 1, rates = {1e-2}, strain = 0.2, out = a.out,
               measure = {every = 0.02, dump = {every = 0.1}}}
"""
dump_path = os.path.join(WORK, "dump.lua")
with open(dump_path, "w") as f:
    f.write(DUMP)
DUMPED = "N32_phi0.8_Q1_rate0.01_run1"


def refused_in_trajectories(name, plant, said):
    """trajectories/DUMPED.h5 planted by plant(target, path): a new run and
    a resumed one are refused, saying why, and the target is untouched."""
    d = os.path.join(WORK, name)
    os.makedirs(os.path.join(d, "trajectories"))
    target = victim(name + "_victim")
    plant(target, os.path.join(d, "trajectories", DUMPED + ".h5"))
    for args in (["run", "--quiet", dump_path, "out=" + d],
                 ["run", "--quiet", "--resume", dump_path, "out=" + d]):
        rc, out = run(args)
        untouched(target)
        assert rc == 1 and said in out and DUMPED in out, out


@case("a symbolic link planted in trajectories/ is never written through")
def _():
    refused_in_trajectories("traj_symlink", os.symlink, "symbolic link")


@case("a hard link planted in trajectories/ is never written into")
def _():
    refused_in_trajectories("traj_hardlink", os.link, "hard links")


@case("a hard-linked .lock is never truncated")
def _():
    d = fresh("lock_hardlink")
    target = victim("lock_victim")
    os.remove(os.path.join(d, ".lock")) if os.path.exists(os.path.join(d, ".lock")) else None
    os.link(target, os.path.join(d, ".lock"))
    for args in (["table", d, "--write"], ["run", "--quiet", "--resume", sweep_path, "out=" + d]):
        rc, out = run(args)
        untouched(target)
        assert rc != 0 and "hard links" in out, out


# ---- every place bagnold writes, planted ------------------------------------
# Each file and folder bagnold writes in a results directory, with a
# symbolic link to a file (or folder) outside, a hard link to an outside
# file (files only: a folder cannot have one), a FIFO, and a plain file
# where a folder belongs; then the command that writes there. Whatever
# it does, it must not hang, nothing outside may change, and where it
# succeeds, what is there afterwards is the directory's own (the plant
# replaced, never written through).

def writes_run(d, name):
    """The sweep resumed with run `name` to compute again."""
    os.remove(os.path.join(d, "runs", name + ".h5"))
    return ["run", "--quiet", "--resume", sweep_path, "out=" + d]


def writes_dump(d, name):
    shutil.rmtree(d)
    os.makedirs(os.path.join(d, "trajectories"))
    return ["run", "--quiet", dump_path, "out=" + d]


PLACES = [  # path in the directory, a file (or a folder), how to have it written
    ("runs/%s.h5" % NAMES[0], True, lambda d: writes_run(d, NAMES[0])),
    ("states/%s.h5" % NAMES[0], True, lambda d: writes_run(d, NAMES[0])),
    ("checkpoints/%s.h5" % NAMES[0], True, lambda d: writes_run(d, NAMES[0])),
    ("trajectories/%s.h5" % DUMPED, True, lambda d: writes_dump(d, DUMPED)),
    ("figures/mu_phi.png", True, lambda d: ["plot", d, "mu_phi"]),
    ("figures/mu_phi.svg", True, lambda d: ["plot", d, "mu_phi"]),
    ("runs.csv", True, lambda d: ["table", d, "--write"]),
    ("summary.csv", True, lambda d: ["table", d, "--write"]),
    (".lock", True, lambda d: ["table", d, "--write"]),
    (".runs.lock", True, lambda d: writes_run(d, NAMES[0])),
    (".sweeps", True, lambda d: ["run", "--quiet", "--shard", "1/2", sweep_path, "out=" + d]),
    ("runs", False, lambda d: writes_run(d, NAMES[0])),
    ("states", False, lambda d: writes_run(d, NAMES[0])),
    ("checkpoints", False, lambda d: writes_run(d, NAMES[0])),
    ("trajectories", False, lambda d: writes_dump(d, DUMPED)),
    ("figures", False, lambda d: ["plot", d, "mu_phi"]),
]


def plant_and_write(k, place, is_file, command, kind):
    d = fresh("matrix%d_%s" % (k, kind))
    args = command(d)  # may remove what the command is to write, first
    path = os.path.join(d, place)
    if os.path.isdir(path) and not os.path.islink(path):
        shutil.rmtree(path)
    elif os.path.lexists(path):
        os.remove(path)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    outside = os.path.join(WORK, "matrix%d_%s_outside" % (k, kind))
    if is_file or kind == "hardlink":
        with open(outside, "w") as f:
            f.write("precious\n")
    else:
        os.mkdir(outside)
    {"symlink": lambda: os.symlink(outside, path),
     "hardlink": lambda: os.link(outside, path),
     "fifo": lambda: os.mkfifo(path),
     "file": lambda: open(path, "w").close()}[kind]()
    rc, out = run(args)
    assert rc != "hung", "%s as a %s: %s hung" % (place, kind, " ".join(args[:2]))
    if os.path.isdir(outside):
        assert os.listdir(outside) == [], "%s as a %s: written through" % (place, kind)
    else:
        untouched(outside)
    if rc == 0 and os.path.lexists(path):  # accepted: what is there is the directory's own
        st = os.lstat(path)
        assert not os.path.islink(path), "%s: the symbolic link was left in place" % place
        assert not stat.S_ISFIFO(st.st_mode), "%s: the FIFO was left in place" % place
        assert not (kind == "hardlink" and os.path.samefile(path, outside)), \
            "%s: the hard link was left in place" % place
    return rc, out


MATRIX = {"refused": 0, "replaced": 0}
for k, (place, is_file, command) in enumerate(PLACES):
    kinds = ("symlink", "hardlink", "fifo") if is_file else ("symlink", "fifo", "file")
    for kind in kinds:
        def one(k=k, place=place, is_file=is_file, command=command, kind=kind):
            rc, _ = plant_and_write(k, place, is_file, command, kind)
            MATRIX["refused" if rc != 0 else "replaced"] += 1
        case("%s planted as a %s: nothing outside changes, nothing hangs" % (place, kind))(one)


# ---- damaged checkpoints, exports -------------------------------------------

@case("a truncated checkpoint is set aside with a warning, and the run recomputed")
def _():
    d = fresh("truncated_checkpoint")
    name = NAMES[3]
    with open(os.path.join(d, "runs", name + ".h5"), "rb") as f:
        data = f.read()
    os.remove(os.path.join(d, "runs", name + ".h5"))
    with open(os.path.join(d, "checkpoints", name + ".h5"), "wb") as f:
        f.write(data[: len(data) // 2])
    rc, out = run(["run", "--quiet", "--resume", sweep_path, "out=" + d])
    assert rc == 0, out
    assert name in out and "set aside" in out, out
    assert os.path.exists(os.path.join(d, "runs", name + ".h5"))
    aside = [n for n in os.listdir(os.path.join(d, "checkpoints")) if n.startswith(name)]
    assert aside and all(not n.endswith(".h5") for n in aside), aside


@case("export refuses a state with NaN positions, as load does")
def _():
    path = os.path.join(WORK, "nan_state.h5")
    rc, out = run(["run", "-e", "bagnold.system{N = 32, phi = 0.8}:save(%s, 's')" % lua_string(path)])
    assert rc == 0, out
    with h5py.File(path, "r+") as f:  # the H5MD positions, and the state's own
        def spoil(name, obj):
            if isinstance(obj, h5py.Dataset) and (name.endswith("position/value")
                                                  or name.endswith("slot_x")):
                v = obj[...]
                v.flat[0] = np.nan
                obj[...] = v
        f.visititems(spoil)
    rc, load_out = run(["run", "-e", "bagnold.load(%s)" % lua_string(path)])
    assert rc == 1, "load accepted NaN positions: " + load_out
    rc, out = run(["export", path, "--xyz", os.path.join(WORK, "nan.xyz")])
    assert rc == 1 and "finite" in out, out
    assert not os.path.exists(os.path.join(WORK, "nan.xyz"))


failed = [(n, why) for n, why in results if why]
for n, why in results:
    print(("ok    " if not why else "FAIL  ") + n + ("" if not why else "\n      " + why))
print("planted: %d refused with a message, %d replaced or set aside"
      % (MATRIX["refused"], MATRIX["replaced"]))
print("%d passed, %d failed" % (len(results) - len(failed), len(failed)))
shutil.rmtree(WORK, ignore_errors=True)
sys.exit(1 if failed else 0)
