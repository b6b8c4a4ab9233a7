#!/usr/bin/python3
"""test_layers.py [LIBRARY_DIR] -- the Lua library's modules form layers.

Reads every lua/bagnold/*.lua, finds its require calls (at the top or inside
a function: a lazy require is still a dependency) and fails on any loop
among the library's modules, on a require whose module name is not a
literal string (it would hide an edge from this test), and on a require of
a bagnold.NAME that is not in the library. On success it prints the
layers, from the ground up: each module requires only modules of the
layers below it. The C module `bagnold` is the ground under all of them.
"""
import os
import re
import sys

NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
LONG = re.compile(r"\[(=*)\[")
SPACE = re.compile(r"\s+")


def long_bracket(src, i):
    """The end of a long bracket [==[ ... ]==] opening at i, or None."""
    m = LONG.match(src, i)
    if not m:
        return None
    close = "]" + m.group(1) + "]"
    j = src.find(close, m.end())
    if j < 0:
        raise ValueError("unfinished long bracket")
    return m.end(), j, j + len(close)


def tokens(src):
    """(kind, value, line) of a Lua source: "name", "string" or "op";
    comments are dropped, a string's value is its text (escapes left as
    written: module names have none)."""
    i, line, n = 0, 1, len(src)
    while i < n:
        c = src[i]
        if c.isspace():
            m = SPACE.match(src, i)
            line += m.group().count("\n")
            i = m.end()
        elif src.startswith("--", i):
            b = long_bracket(src, i + 2)
            if b:
                line += src.count("\n", i, b[2])
                i = b[2]
            else:
                j = src.find("\n", i)
                i = n if j < 0 else j
        elif c in "\"'":
            j = i + 1
            while j < n and src[j] != c:
                if src[j] == "\\":
                    j += 1
                if src[j] == "\n" and src[j - 1] != "\\":
                    raise ValueError("line %d: unfinished string" % line)
                j += 1
            yield "string", src[i + 1:j], line
            line += src.count("\n", i, j)
            i = j + 1
        elif c == "[" and long_bracket(src, i):
            start, stop, end = long_bracket(src, i)
            yield "string", src[start:stop], line
            line += src.count("\n", i, end)
            i = end
        elif NAME.match(src, i):
            m = NAME.match(src, i)
            yield "name", m.group(), line
            i = m.end()
        else:
            yield "op", c, line
            i += 1


def requires(src):
    """The modules a source requires, [(module, line)]; raises on a
    require whose argument is not a literal string."""
    t = list(tokens(src))
    found = []
    for k, (kind, value, line) in enumerate(t):
        if kind != "name" or value != "require":
            continue
        if k > 0 and t[k - 1][0] == "op" and t[k - 1][1] in ".:":
            continue  # a field of that name (x.require), not the function
        nxt = t[k + 1: k + 4]
        if nxt and nxt[0][0] == "string":
            found.append((nxt[0][1], line))
        elif (len(nxt) == 3 and nxt[0] == ("op", "(", nxt[0][2]) and nxt[1][0] == "string"
              and nxt[2][:2] == ("op", ")")):
            found.append((nxt[1][1], line))
        else:
            raise ValueError("line %d: require of a module named at run time: "
                             "name it as a literal string, so that its layer is plain" % line)
    return found


def graph(sources):
    """{module: [(required module, line)]} over the library's own modules."""
    g = {}
    for module, src in sources.items():
        edges = []
        for dep, line in requires(src):
            if dep.startswith("bagnold.") and dep not in sources:
                raise ValueError("%s:%d requires %s, which is not in the library"
                                 % (module, line, dep))
            if dep in sources:
                edges.append((dep, line))
        g[module] = edges
    return g


def cycle(g):
    """A loop of g as [(module, line of its require of the next)], or None."""
    state, path = {}, []

    def visit(m):
        state[m] = "open"
        for dep, line in g[m]:
            path.append((m, line))
            if state.get(dep) == "open":
                start = [p[0] for p in path].index(dep)
                return path[start:]
            if dep not in state:
                found = visit(dep)
                if found:
                    return found
            path.pop()
        state[m] = "done"
        return None

    for m in sorted(g):
        if m not in state:
            found = visit(m)
            if found:
                return found
    return None


def layers(g):
    """The modules by layer: 0 needs no library module, k needs layer k-1 at most."""
    depth = {}

    def d(m):
        if m not in depth:
            depth[m] = 1 + max([d(dep) for dep, _ in g[m]], default=-1)
        return depth[m]

    out = {}
    for m in g:
        out.setdefault(d(m), []).append(m)
    return [sorted(out[k]) for k in sorted(out)]


def self_check():
    """The parser on what could fool it: requires in comments and strings
    are none, every written form is one, a loop and a hidden name are found."""
    src = '''-- require "bagnold.c1"
    --[==[ require("bagnold.c2") ]==]
    local s = "require('bagnold.c3')" .. [[require "bagnold.c4"]] .. 'x\\'require "bagnold.c5"'
    local a = require "bagnold.a"
    local b = require("bagnold.b")
    local c = require 'bagnold.c'
    local d = require [[bagnold.d]]
    local e = package.require
    local function lazy() return require ( "bagnold.e" ) end
    '''
    got = [m for m, _ in requires(src)]
    assert got == ["bagnold.a", "bagnold.b", "bagnold.c", "bagnold.d", "bagnold.e"], got
    try:
        requires("local name = 'bagnold.x'\nlocal x = require(name)\n")
        raise AssertionError("a require of a name given at run time passed")
    except ValueError as e:
        assert "line 2" in str(e), e
    loop = {"bagnold.p": [("bagnold.t", 638)], "bagnold.t": [("bagnold.p", 16)],
            "bagnold.q": [("bagnold.p", 3)]}
    assert cycle(loop) == [("bagnold.p", 638), ("bagnold.t", 16)], cycle(loop)
    assert cycle({"bagnold.p": [("bagnold.t", 1)], "bagnold.t": []}) is None


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    lib = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "lua", "bagnold")
    self_check()
    sources = {}
    for f in sorted(os.listdir(lib)):
        if f.endswith(".lua"):
            with open(os.path.join(lib, f), encoding="utf-8") as fh:
                sources["bagnold." + f[:-4]] = fh.read()
    if len(sources) < 2:
        print("FAILED: %s holds %d Lua modules" % (lib, len(sources)))
        return 1
    try:
        g = graph(sources)
    except ValueError as e:
        print("FAILED: %s" % e)
        return 1
    loop = cycle(g)
    if loop:
        steps = ["%s (line %d)" % (m, line) for m, line in loop]
        print("FAILED: the Lua library's requires loop: %s -> %s" % (" -> ".join(steps), loop[0][0]))
        print("move what both need into a module below them both")
        return 1
    for k, mods in enumerate(layers(g)):
        print("layer %d: %s" % (k, ", ".join(
            "%s (needs %s)" % (m, ", ".join(sorted({d for d, _ in g[m]})) or "only bagnold")
            for m in mods)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
