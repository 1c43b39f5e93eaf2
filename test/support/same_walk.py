"""same_walk.py SIL_JSON WALK_JSON STEPS LABEL: a lockstep SIL walk over LCM (tools/sil --json) and
the same walk in one process (walk --json) are the same walk, bit for bit: the same robot draw,
STEPS steps on both, no state dropped for any reason but a re-sent one, and every step's
controller, energy, duration and length equal. Exit 1 (an assertion) on the first difference."""

import json
import sys

sil_path, walk_path, steps, label = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
with open(sil_path) as f:
    a = json.load(f)
with open(walk_path) as f:
    b = json.load(f)
assert a["robot"] == b["robot"], (a["robot"], b["robot"])
assert a["steps_completed"] == b["steps_completed"] == steps, (a["steps_completed"], b["steps_completed"])
# A busy machine may make the plant re-send a waiting state (a repeated seq): not a lost state.
bad = {k: v for k, v in a["firmware_stats"]["drops"].items() if k != "repeated_seq" and v}
assert not bad, bad
for x, y in zip(a["steps"], b["steps"]):
    assert x["controller_index"] == y["controller_index"], (x["k"], x["controller_index"], y["controller_index"])
    for key in ("energy_J", "duration_s", "length_m"):
        assert x[key] == y[key], (x["k"], key, x[key], y[key])
print(f"{label}: lockstep over LCM and in-process identical over {a['steps_completed']} steps")
