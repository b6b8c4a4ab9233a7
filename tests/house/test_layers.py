"""test_layers.py SOURCE — the layers' dependency rule, read from the
#include lines of every C file in core/, analysis/, lua/, cmd/ and the
public headers (doc/ARCHITECTURE.md):

  include/bagnold  the public API: includes only itself
  core/engine      the engine: itself
  core/measure     the measurement: the engine and itself
  core/store       the store: the engine, the measurement and itself
  analysis         fits and pictures: the engine and itself
  lua              the bindings: the analysis and itself
  cmd              the command: the bindings, the analysis and itself

every layer also the public API, as <bagnold/x.h>. Fails on an include that
goes the wrong way, on a quoted include it cannot find, on a public header
included by a path of its own, on hdf5.h outside the store or lua.h in
core/, and on a loop: a file whose includes lead back to it, with x.c and
x.h of one folder counted as one (the loop of integrate.c and
overdamped.c, each including the other's header, was one). CMake enforces
the same rule with include paths (a wrong-way include does not compile);
this test says which rule broke and finds the loops, which it cannot.

Every loop fails: the last one, in the bindings (lsystem -> lparallel ->
lserial -> lsystem), went when a run's threads moved to threads.c."""
import os
import re
import sys

LAYERS = {
    "include/bagnold": [],
    "core/engine": [],
    "core/measure": ["core/engine"],
    "core/store": ["core/engine", "core/measure"],
    "analysis": ["core/engine"],
    "lua": ["analysis"],
    "cmd": ["lua", "analysis"],
}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)


def main(source):
    errors = []
    files = {}  # path relative to source -> its layer
    for layer in LAYERS:
        top = os.path.join(source, layer)
        for name in sorted(os.listdir(top)):
            if name.endswith((".c", ".h")):
                files[f"{layer}/{name}"] = layer
    public = {os.path.basename(f) for f, l in files.items() if l == "include/bagnold"}
    edges = {}  # node (layer/stem) -> {node: the include line that made it}

    def node(path):
        return os.path.splitext(path)[0]

    for path, layer in files.items():
        text = open(os.path.join(source, path), encoding="utf-8").read()
        for kind, target in INCLUDE.findall(text):
            if kind == "<":
                if target.startswith("bagnold/"):
                    dest = "include/" + target
                    if dest not in files:
                        errors.append(f"{path}: <{target}> is no public header")
                        continue
                elif target.startswith("hdf5") and layer != "core/store":
                    errors.append(f"{path}: includes <{target}>: only core/store may")
                    continue
                elif target in ("lua.h", "lauxlib.h", "lualib.h") and layer.startswith(("core", "include")):
                    errors.append(f"{path}: includes <{target}>: the core knows no Lua")
                    continue
                else:
                    continue
            else:
                if target in public:
                    errors.append(f'{path}: includes "{target}": a public header is '
                                  f"<bagnold/{target}>")
                    continue
                seen = [l for l in [layer] + LAYERS[layer] + list(LAYERS)
                        if f"{l}/{target}" in files]
                if not seen:
                    errors.append(f'{path}: "{target}" is not in any layer')
                    continue
                dest = f"{seen[0]}/{target}"
                if seen[0] != layer and seen[0] not in LAYERS[layer]:
                    errors.append(f'{path}: includes "{target}" of {seen[0]}: {layer} may '
                                  f"include only {', '.join([layer] + LAYERS[layer])}")
                    continue
            if node(dest) != node(path):
                edges.setdefault(node(path), {})[node(dest)] = f"{path} includes {target}"

    # loops: a depth-first search that reports each back edge's cycle
    state, stack = {}, []

    def visit(n):
        state[n] = 1
        stack.append(n)
        for m in sorted(edges.get(n, {})):
            if state.get(m) == 1:
                cycle = stack[stack.index(m):] + [m]
                why = "; ".join(edges[a][b] for a, b in zip(cycle, cycle[1:]))
                line = "include loop " + " -> ".join(cycle) + f" ({why})"
                errors.append(line)
            elif m not in state:
                visit(m)
        stack.pop()
        state[n] = 2

    for n in sorted(edges):
        if n not in state:
            visit(n)
    for e in errors:
        print("FAILED:", e)
    print(f"{len(files)} files, {sum(len(v) for v in edges.values())} includes between "
          f"files, {len(errors)} broken rules")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
