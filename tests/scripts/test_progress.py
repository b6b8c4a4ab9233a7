"""test_progress.py BAGNOLD — -j's progress on a terminal (a pty): a worker's
"finished" line clears the parent's bar instead of running into it
("ETA 0:03finished N512..."), and the bar tells no time left before the
first task is done (it said "0 of 4 tasks done, ETA 0:00")."""
import os
import pty
import subprocess
import sys
import tempfile

bagnold = sys.argv[1]
with tempfile.TemporaryDirectory() as tmp:
    script = os.path.join(tmp, "sweep.lua")
    with open(script, "w") as f:
        f.write('require("bagnold.protocol").sweep{N = 256, phi = 0.8, Q = {1, 2}, '
                'rates = {1e-3}, strain = 0.5, runs = 2, out = "%s/out"}\n' % tmp)
    master, slave = pty.openpty()
    p = subprocess.Popen([bagnold, "run", "-j", "2", script], stdin=slave, stdout=slave,
                         stderr=slave, close_fds=True)
    os.close(slave)
    out = b""
    while True:
        try:
            chunk = os.read(master, 4096)
        except OSError:  # EIO: the other side closed
            break
        if not chunk:
            break
        out += chunk
    rc = p.wait()
text = out.decode("utf-8", "replace")
failed = []
if rc != 0:
    failed.append("exit %d" % rc)
if text.count("finished N256") != 4:
    failed.append("not 4 finished lines")
for k in range(len(text)):
    if text.startswith("finished N256", k) and not (k == 0 or text[k - 1] == "\n"
                                                    or text[:k].endswith("\r\x1b[K")):
        failed.append("a finished line runs into what came before: %r" % text[max(0, k - 60):k + 20])
if " 0 of 4 tasks done" in text and "ETA 0:00" in text.split(" 0 of 4 tasks done", 1)[1][:40]:
    failed.append("the bar tells ETA 0:00 before any task is done")
if failed:
    print(repr(text))
    print("FAILED: " + "; ".join(failed))
    sys.exit(1)
print("0 failed")
