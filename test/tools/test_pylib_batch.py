#!/usr/bin/env python3
"""tools/pylib/batch.py: results in the jobs' order whatever finishes first, at most K at once, the
progress on a log as newline-separated lines ending at the total (no carriage returns), a bar on a
terminal, and a job's exception raised to the caller. Usage: test_pylib_batch.py ROOT"""

import io
import os
import sys
import threading
import time

sys.path.insert(0, os.path.join(sys.argv[1] if len(sys.argv) > 1 else ".", "tools"))
from pylib import batch

running, peak, lock = [0], [0], threading.Lock()


def job(x):
    with lock:
        running[0] += 1
        peak[0] = max(peak[0], running[0])
    time.sleep(0.02 * (6 - x))  # the first jobs finish last
    with lock:
        running[0] -= 1
    return x * x


log = io.StringIO()
assert list(batch.run(job, range(6), 2, "test-batch", unit="walk", out=log)) == [0, 1, 4, 9, 16, 25]
assert peak[0] == 2, peak
text = log.getvalue()
assert "\r" not in text and text.splitlines()[-1].startswith("test-batch: 6/6 walks, "), repr(text)
assert "s left" in text, text


class Terminal(io.StringIO):
    def isatty(self):
        return True


tty = Terminal()
assert list(batch.run(job, range(3), 3, "test-bar", unit="walk", out=tty)) == [0, 1, 4]
assert "\r" in tty.getvalue() and "3/3" in tty.getvalue(), repr(tty.getvalue())

quiet = io.StringIO()
assert list(batch.run(job, [], 2, "empty", out=quiet)) == [] and quiet.getvalue() == ""
assert list(batch.run(job, [1], 2, None, out=quiet)) == [1] and quiet.getvalue() == ""
try:
    list(batch.run(lambda x: 1 // x, [1, 0, 2], 2, None))
    raise SystemExit("a job's exception was not raised")
except ZeroDivisionError:
    pass
print("pylib.batch: ordered results, at most K at once, progress lines and bar, exceptions raised")
