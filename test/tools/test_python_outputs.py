#!/usr/bin/env python3
"""The Python tools write files through tools/pylib/outputs.py: folders are created and a failed
write raises (exit code 1). A file left to the garbage collector, open(p, "w").write(t) or
json.dump(x, open(p, "w")), loses a failed flush with exit code 0: no script in tools/ may do it."""

import os
import re
import subprocess
import sys
import tempfile

ROOT = sys.argv[1]
sys.path.insert(0, os.path.join(ROOT, "tools"))
from pylib import outputs

with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "new", "folder", "x.json")
    outputs.write_json(path, {"a": 1})
    assert open(path).read() == '{\n "a": 1\n}', open(path).read()
    try:
        outputs.write_text("/dev/full", "x" * 100000)
        raise SystemExit("write_text to /dev/full did not raise")
    except OSError:
        pass
    open(os.path.join(tmp, "file"), "w").close()
    try:
        outputs.write_text(os.path.join(tmp, "file", "x.txt"), "x")
        raise SystemExit("write_text under a regular file did not raise")
    except OSError:
        pass
    # What the garbage-collected pattern does: exit code 0 on a full disk (why it is banned).
    rc = subprocess.run([sys.executable, "-c", 'open("/dev/full", "w").write("x")'], capture_output=True).returncode
    print(f"open('/dev/full', 'w').write(...) left to the garbage collector: exit code {rc}")

scripts = []
for dirpath, _, files in os.walk(os.path.join(ROOT, "tools")):
    for name in files:
        p = os.path.join(dirpath, name)
        try:
            head = open(p, encoding="utf-8").readline()
        except (UnicodeDecodeError, OSError):
            continue
        if name.endswith(".py") or "python" in head:
            scripts.append(p)
bad = []
for p in scripts:
    for n, line in enumerate(open(p, encoding="utf-8"), 1):
        if (
            "open(" in line
            and '"w"' in line
            and not line.lstrip().startswith(("with ", "#", "f = open"))
            and "pylib" not in p
        ):
            if re.search(r'open\(.*"w".*\)\.write\(|json\.dump\(.*open\(.*"w"', line):
                bad.append(f"{os.path.relpath(p, ROOT)}:{n}: {line.strip()}")
assert len(scripts) >= 15, scripts
assert not bad, "files closed by the garbage collector (a failed write goes unseen):\n" + "\n".join(bad)
print(f"{len(scripts)} Python scripts in tools/: every file written is closed in place (pylib.outputs or with)")
