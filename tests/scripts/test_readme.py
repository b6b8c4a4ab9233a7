"""test_readme.py BAGNOLD README — every ```lua and ```python snippet of the
README runs as pasted: in order, each a whole script of its own, in one
fresh directory (the Python snippet reads what the Lua before it wrote).
Exit 77 (skipped) without h5py or pandas."""
import os
import re
import subprocess
import sys
import tempfile

bagnold, readme = os.path.abspath(sys.argv[1]), sys.argv[2]
try:
    import h5py, pandas  # noqa: F401  (what the Python snippets use)
except ImportError:
    print("h5py or pandas missing: skipped")
    sys.exit(77)
text = open(readme, encoding="utf-8").read()
snippets = re.findall(r"^```(lua|python)\n(.*?)^```$", text, re.M | re.S)
if len(snippets) < 7:
    print("FAILED: only %d snippets found" % len(snippets))
    sys.exit(1)
failed = 0
with tempfile.TemporaryDirectory() as work:
    for k, (lang, code) in enumerate(snippets, 1):
        path = os.path.join(work, "snippet%d.%s" % (k, "lua" if lang == "lua" else "py"))
        with open(path, "w", encoding="utf-8") as f:
            f.write(code)
        cmd = [bagnold, "run", "--quiet", path] if lang == "lua" else ["/usr/bin/python3", path]
        r = subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=120)
        if r.returncode != 0:
            failed += 1
            print("FAILED: snippet %d (%s), exit %d:\n%s%s--- its code:\n%s"
                  % (k, lang, r.returncode, r.stdout[-2000:], r.stderr[-2000:], code))
print("%d snippets, %d failed" % (len(snippets), failed))
sys.exit(1 if failed else 0)
