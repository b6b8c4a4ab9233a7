#!/bin/sh
# test_install.sh BUILD SOURCE — installs into a temporary prefix (as a
# user who is not root would) and uses what was installed the three ways a
# user can: the example built with pkg-config, and with CMake's
# find_package(bagnold); the Lua module from Debian's stock lua5.4, running
# a short shear and the protocol library; the command and its man page.
set -eu
build=$1
source=$2
prefix=$(mktemp -d "${TMPDIR:-/tmp}/bagnold-install-XXXXXX")
trap 'rm -rf "$prefix"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" > /dev/null || fail "cmake --install"
pc=$(find "$prefix" -name bagnold.pc)
[ -n "$pc" ] || fail "no bagnold.pc installed"
libdir=$(dirname "$(dirname "$pc")")
for f in bin/bagnold include/bagnold/bagnold.h include/bagnold/system.h share/man/man1/bagnold.1 \
         share/lua/5.4/bagnold/protocol.lua; do
  [ -e "$prefix/$f" ] || fail "$f is not installed"
done
for f in libbagnold.a libbagnold.so lua/5.4/bagnold.so cmake/bagnold/bagnoldConfig.cmake; do
  [ -e "$libdir/$f" ] || fail "$libdir/$f is not installed"
done
[ -z "$(find "$prefix/include" -name 'h5.h')" ] || fail "an internal header is installed"
nm -D --defined-only "$libdir/libbagnold.so" | awk '{print $3}' | grep -v '^bg_' | grep -q . \
  && fail "libbagnold.so exports names outside bg_*"
# the wall: every exported name is declared in an installed header, and the
# engine's insides (neighbour list, force loop, HDF5 layer) are not there
for sym in $(nm -D --defined-only "$libdir/libbagnold.so" | awk '{print $3}'); do
  grep -q -w "$sym" "$prefix"/include/bagnold/*.h || fail "$sym is exported but not public"
done
for internal in bg_near_filter bg_forces_compute bg_integrate bg_neighbors_build h5_open; do
  nm -D --defined-only "$libdir/libbagnold.so" | grep -q -w "$internal" \
    && fail "the internal $internal is exported"
done
for h in system_impl.h neighbors.h near.h forces.h box.h dynamics.h steppers.h step.h stress.h; do
  [ -z "$(find "$prefix/include" -name "$h")" ] || fail "the internal header $h is installed"
done
# the engine alone: libm, HDF5, OpenMP (the fits' GSL and the pictures' cairo
# belong to the command and the Lua module), under the bumped soname
needed=$(readelf -d "$libdir/libbagnold.so" | sed -n 's/.*NEEDED.*\[\(.*\)\]/\1/p')
echo "$needed" | grep -E -q 'gsl|cairo|lua' && fail "libbagnold.so needs $(echo $needed)"
readelf -d "$libdir/libbagnold.so" | grep -q 'SONAME.*libbagnold\.so\.1\]' \
  || fail "libbagnold.so's soname is not libbagnold.so.1"
[ -z "$(find "$prefix/include" -name 'fit.h' -o -name 'picture.h')" ] \
  || fail "the analysis headers are installed with the engine's"

# C, through pkg-config (shared, then static)
export PKG_CONFIG_PATH="$libdir/pkgconfig"
# (no LD_LIBRARY_PATH and no rpath of our own: the recipes carry it)
cc -std=c11 "$source/examples/shear.c" $(pkg-config --cflags --libs bagnold) \
   -o "$prefix/shear" || fail "building the example with pkg-config"
env -u LD_LIBRARY_PATH "$prefix/shear" 64 | grep -q "B_p = " \
  || fail "the example (pkg-config, shared) does not start without LD_LIBRARY_PATH"
cc -std=c11 "$source/examples/shear.c" $(pkg-config --cflags bagnold) "$libdir/libbagnold.a" \
   $(pkg-config --libs --static bagnold | sed "s/-lbagnold//") -o "$prefix/shear_static" \
   || fail "static link"
"$prefix/shear_static" 64 | grep -q "B_p = " || fail "the example (static)"

# C, through CMake
cmake -S "$source/examples" -B "$prefix/example-build" -DCMAKE_PREFIX_PATH="$prefix" \
      > /dev/null || fail "find_package(bagnold)"
cmake --build "$prefix/example-build" > /dev/null || fail "building the example with CMake"
env -u LD_LIBRARY_PATH "$prefix/example-build/shear" 64 | grep -q "B_p = " \
  || fail "the example (CMake) does not start without LD_LIBRARY_PATH"

# Lua: require "bagnold.protocol" alone, with only the C module on the path
LUA_CPATH="$libdir/lua/5.4/?.so;;" LUA_PATH="" lua5.4 -e '
  local protocol = require "bagnold.protocol"
  assert(type(protocol.sweep) == "function")
  assert(require("bagnold").version and require("bagnold.table").write)
  print("alone")' | grep -q "alone" || fail "require bagnold.protocol alone under lua5.4"
for m in points figures; do  # the library's layers, each the first thing required
  LUA_CPATH="$libdir/lua/5.4/?.so;;" LUA_PATH="" lua5.4 -e "assert(require('bagnold.$m'))" \
    || fail "require bagnold.$m alone under lua5.4"
done

# Lua: the stock interpreter, the module on package.cpath
LUA_CPATH="$libdir/lua/5.4/?.so;;" LUA_PATH="$prefix/share/lua/5.4/?.lua;;" lua5.4 -e '
  local b = require "bagnold"
  local protocol = require "bagnold.protocol"
  local s = b.system{N = 64, phi = 0.80, Q = 1, rate = 1e-3, seed = 1}
  s:run{strain = 0.2}
  local p = s:pressure().total
  assert(p.xx > 0 and p.yy > 0, "a sheared system has a positive pressure")
  local m = s:measure{strain = 0.2, every = 0.01}
  assert(m.Bp > 0 and type(m.err.Bp) == "number")  -- 10 samples: an error unknown, NaN
  local r = protocol.sweep{N = 64, phi = 0.8, rates = {1e-3}, strain = 0.2}
  assert(#r.points == 1)
  assert(b.resuming == false)
  print("lua5.4: bagnold " .. b.version .. ", B_p = " .. m.Bp)' | grep -q "B_p = " \
  || fail "the Lua module from lua5.4"

# the command and its man page
"$prefix/bin/bagnold" --version | grep -q "^bagnold " || fail "bagnold --version"
MANWIDTH=80 man -l -P cat "$prefix/share/man/man1/bagnold.1" 2>/dev/null > "$prefix/man.txt"
grep -q "resume" "$prefix/man.txt" || fail "the man page does not render"
# made from the command's help: every option, subcommand and figure is in it
for word in -j --threads --shard --quiet --resume --traceback --thermo --estimate plot table \
            --write --runs --tsv $("$prefix/bin/bagnold" plot --help | sed -n 's/^  //p'); do
  grep -q -- "$word" "$prefix/man.txt" || fail "the man page lacks $word"
done
echo "0 failed"
