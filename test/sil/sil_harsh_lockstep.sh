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
python3 "$root/test/support/same_walk.py" "$out/sil.json" "$out/walk.json" 8 "harsh robot (rigid gears), seed 11"
python3 -c 'import json, sys; assert json.load(open(sys.argv[1]))["robot"]["profile"] == "harsh"' "$out/sil.json"
