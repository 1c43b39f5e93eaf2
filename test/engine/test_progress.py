#!/usr/bin/env python3
"""The campaign engine's progress: on a terminal a tqdm bar that ends at the total with the rate,
the time left and the shards; on a log one line a shard at most every 2 s, newline-separated
(no carriage returns in the file), ending with the total."""

import io
import os
import sys

sys.path.insert(0, os.path.join(sys.argv[1], "tools"))
from engine.run import Progress


class Terminal(io.StringIO):
    def isatty(self):
        return True


tty = Terminal()
p = Progress("dwell-test", 3, 12, tty)
for _ in range(3):
    p.add(4, 400)
text = tty.getvalue()
assert "\r" in text and "dwell-test" in text, text
last = text.split("\r")[-1]
assert "12/12" in last and "3/3 shards" in last and "walk/s" in last and "<00:00" in last, repr(last)
print("terminal:", last.strip())

log = io.StringIO()
p = Progress("dwell-test", 3, 12, log)
for _ in range(3):
    p.add(4, 400)
lines = log.getvalue().splitlines()
assert "\r" not in log.getvalue(), log.getvalue()
assert lines and lines[-1].startswith("dwell-test: 3/3 shards, 12/12 walks") and "s left" in lines[-1], lines
print("log:", lines[-1])
