#!/bin/sh
# test_full_disk.sh — a results directory on a full disk (a 2 MB tmpfs):
# the run that does not fit fails with "No space left on device" and a
# clean exit, and every run finished before it reads back intact; on the
# same disk made read-only, opening the store to write is refused at once.
#   sh test_full_disk.sh BAGNOLD      (needs root to mount; else skipped)
set -u
bagnold=$1
mnt=$(mktemp -d)
trap 'umount "$mnt" 2>/dev/null; rmdir "$mnt"' EXIT
if ! mount -t tmpfs -o size=2m tmpfs "$mnt" 2>/dev/null; then
  echo "cannot mount a tmpfs here (not root?): skipped"
  exit 77
fi
out=$("$bagnold" run -e "
  local store = bagnold.open('$mnt/r', 'new')
  for q = 1, 40 do
    local s = bagnold.system{N = 1024, phi = 0.8, Q = q, rate = 1e-2}
    s:measure{steps = 20, store = store, name = 'q' .. q}
  end" 2>&1)
rc=$?
fail() { echo "FAILED: $*"; echo "$out"; exit 1; }
[ "$rc" -eq 1 ] || fail "exit status $rc, not 1"
echo "$out" | grep -q "No space left on device" || fail "the message does not name the full disk"
written=$(ls "$mnt/r/runs" | grep -c '\.h5$')
[ "$written" -ge 2 ] && [ "$written" -lt 40 ] || fail "$written runs fit: the disk was not filled"
ls "$mnt/r/runs" | grep -q tmp- && fail "a temporary file was left behind"
"$bagnold" run -e "
  local n = 0
  for _, r in ipairs(bagnold.open('$mnt/r'):runs()) do
    assert(r.Bp == r.Bp and r.samples > 0, r.name)
    n = n + 1
  end
  assert(n == $written, n)" || fail "the finished runs do not read back"
echo "full disk: $written runs intact, the next refused cleanly"

# figures onto the full disk: gnuplot's empty files are never taken for
# figures; the command fails and names the cause, and leaves none behind
mkdir "$mnt/figs"
dd if=/dev/zero of="$mnt/filler" bs=64k 2>/dev/null
out=$("$bagnold" plot "$mnt/r" -o "$mnt/figs" Bp_el_Q 2>&1)
[ $? -eq 1 ] || fail "plot onto a full disk did not fail"
echo "$out" | grep -Eq "disk full|No space left" || fail "plot does not name the full disk"
[ -z "$(find "$mnt/figs" -type f -size 0)" ] || fail "plot left empty figure files"
rm -f "$mnt/filler"
echo "full disk: plot fails cleanly"

# a read-only disk: a store opened to write is refused at once, before any work
mount -o remount,ro "$mnt" || fail "cannot remount read-only"
out=$("$bagnold" run -e "bagnold.open('$mnt/r', 'append')" 2>&1)
[ $? -eq 1 ] || fail "append on a read-only disk was not refused"
echo "$out" | grep -q "cannot write there (Read-only file system)" \
  || fail "the message does not name the read-only disk"
echo "read-only disk: refused at open"
