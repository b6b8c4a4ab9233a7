"""test_calls.py BUILD — the layers' rule for calls, read from the object
files of the build with nm: which file's code uses which file's symbols
(functions and tables alike), whatever header declared them.

test_layers.py reads the #include lines; a call can go where no include
shows it, through a public header that one file declares and another
defines (params.h's safe step, defined in the engine's timestep.c, once
called from params.c while timestep.c read the table of dynamics that
called it back). This test fails on

  - a loop: files whose symbols lead back to the first (a table that
    points at a function which reads the table is one);
  - a call down-up: a layer using a symbol of a layer above it (the engine
    of the measurement, the measurement of the store, the core of Lua).

The layers and their order are doc/ARCHITECTURE.md's."""
import collections
import os
import subprocess
import sys

# each target's folder of objects, and the targets its code may use
LAYERS = {
    "bagnold_engine": [],
    "bagnold_measure": ["bagnold_engine"],
    "bagnold_store": ["bagnold_engine", "bagnold_measure"],
    "bagnold_analysis": ["bagnold_engine"],
    "bagnold_lua": ["bagnold_engine", "bagnold_measure", "bagnold_store", "bagnold_analysis"],
    "bagnold": ["bagnold_lua", "bagnold_engine", "bagnold_measure", "bagnold_store",
                "bagnold_analysis"],
}


def objects(build):
    found = {}
    for root, _, names in os.walk(build):
        target = os.path.basename(root)[:-len(".dir")] if root.endswith(".dir") else None
        if target not in LAYERS:
            continue
        for name in names:
            if name.endswith(".c.o"):
                found[os.path.join(root, name)] = (target, name[:-len(".c.o")])
    return found


def symbols(path):
    defined, used = set(), set()
    out = subprocess.run(["nm", path], capture_output=True, text=True, check=True).stdout
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[1] in "TDBRC":
            defined.add(parts[2])
        elif len(parts) == 2 and parts[0] == "U":
            used.add(parts[1])
    return defined, used


def main(build):
    files = objects(build)
    if len(files) < 20:
        print(f"FAILED: only {len(files)} object files under {build}: build first")
        return 1
    owner, uses = {}, {}
    for path, node in files.items():
        defined, used = symbols(path)
        uses[node] = used
        for s in defined:
            owner.setdefault(s, node)
    edges = collections.defaultdict(dict)  # node -> {node: a symbol}
    errors = []
    for node, used in uses.items():
        for s in sorted(used):
            other = owner.get(s)
            if other is None or other == node:
                continue
            edges[node].setdefault(other, s)
            if other[0] != node[0] and other[0] not in LAYERS[node[0]]:
                errors.append(f"{node[1]}.c ({node[0]}) uses {s} of {other[1]}.c ({other[0]}): "
                              f"a layer below calls one above")
    # loops: strongly connected components (Tarjan), each reported once
    index, low, stack, on, count = {}, {}, [], set(), [0]
    sys.setrecursionlimit(100000)

    def connect(v):
        index[v] = low[v] = count[0]
        count[0] += 1
        stack.append(v)
        on.add(v)
        for w in edges[v]:
            if w not in index:
                connect(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            part = []
            while True:
                w = stack.pop()
                on.discard(w)
                part.append(w)
                if w == v:
                    break
            if len(part) > 1:
                why = "; ".join(f"{a[1]}.c uses {edges[a][b]} of {b[1]}.c"
                                for a in sorted(part) for b in sorted(edges[a]) if b in part)
                errors.append("call loop among " + ", ".join(sorted(f"{n[1]}.c" for n in part))
                              + f" ({why})")

    for v in sorted(uses):
        if v not in index:
            connect(v)
    for e in errors:
        print("FAILED:", e)
    print(f"{len(files)} object files, {sum(len(v) for v in edges.values())} uses between "
          f"files, {len(errors)} broken rules")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
