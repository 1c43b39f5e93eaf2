#!/usr/bin/env bash
# The harsh robot (--robot harsh, here with --rigid-gears so that today's firmware walks it; seed 11)
# over LCM in lockstep (tools/sil: sil-plant and the firmware binary) walks exactly like `walk
# --plant ode` in one process: tools/sil forwards the harsh options, and every harsh draw (plant
# and sensors) is the same on both paths, bit for bit.
set -euo pipefail
root=$1; bin=$2; out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
robot=(--robot harsh --rigid-gears --robot-seed 11)
"$root/tools/sil" --no-build --ramp-ms 0 --steps 8 --payload-kg 0.25 --supervisor bracket "${robot[@]}" --log-dir "$out/h" --json "$out/sil.json" > "$out/sil.log"
"$bin/walk" --plant ode --supervisor bracket --payload-kg 0.25 --steps 8 "${robot[@]}" --quiet --json "$out/walk.json" > /dev/null
python3 - "$out/sil.json" "$out/walk.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["robot"] == b["robot"] and a["robot"]["profile"] == "harsh", (a["robot"], b["robot"])
assert a["steps_completed"] == b["steps_completed"] == 8, (a["steps_completed"], b["steps_completed"])
bad = {k: v for k, v in a["firmware_stats"]["drops"].items() if k != "repeated_seq" and v}
assert not bad, bad
for x, y in zip(a["steps"], b["steps"]):
    assert x["controller_index"] == y["controller_index"], (x["k"], x["controller_index"], y["controller_index"])
    for key in ("energy_J", "duration_s", "length_m"):
        assert x[key] == y[key], (x["k"], key, x[key], y[key])
print(f"harsh robot (rigid gears), seed 11: lockstep over LCM and in-process identical over {a['steps_completed']} steps")
PY
