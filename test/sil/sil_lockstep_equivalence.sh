#!/usr/bin/env bash
# The lockstep ODE plant and the firmware binary over LCM walk exactly like `walk --plant ode`
# in one process: the same per-step energy, duration and controller, bit for bit.
set -euo pipefail
root=$1; bin=$2; out=$(mktemp -d)
"$root/tools/sil" --no-build --ramp-ms 0 --steps 12 --payload-kg 0.25 --supervisor bracket --log-dir "$out" --json "$out/sil.json" > "$out/sil.log"
"$bin/walk" --plant ode --supervisor bracket --payload-kg 0.25 --steps 12 --quiet --json "$out/walk.json" > /dev/null
python3 - "$out/sil.json" "$out/walk.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["steps_completed"] == b["steps_completed"] == 12, (a["steps_completed"], b["steps_completed"])
worst = 0.0
for x, y in zip(a["steps"], b["steps"]):
    assert x["controller_index"] == y["controller_index"], (x["k"], x["controller_index"], y["controller_index"])
    for key in ("energy_J", "duration_s", "length_m"):
        worst = max(worst, abs(x[key] - y[key]))
print(f"lockstep over LCM vs in-process: 12 steps, worst difference {worst:.3e}")
assert worst <= 1e-9, worst
PY
rm -rf "$out"
