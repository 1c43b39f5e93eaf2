#!/usr/bin/env bash
# Walks on the harsh robot (--robot harsh: realistic's errors plus those outside the firmware's
# model forms, sil/ode/README.md "Robot profiles") and on slopes, in one process, 20 and 15 steps.
# - harsh, seed 11 (chosen before it was run), 200 g: the same seed twice gives the same walk bit
#   for bit (wall time aside); whether it falls is printed, not asserted: today's firmware falls on
#   it in the first step (the gear compliance; docs in the README). The same robot with rigid gears
#   (--rigid-gears: every other harsh error on) must walk all 20 steps.
# - the ideal robot on +2 and -2 degrees (--ground-slope-deg), 15 steps: no fall.
# The rates over seeds and slopes are tools/harsh-sweep's.
set -euo pipefail
bin=$1; out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
walk() { "$bin/walk" --plant ode --supervisor bracket --payload-kg 0.2 --quiet "$@"; }
walk --robot harsh --robot-seed 11 --steps 20 --json "$out/h1.json" >/dev/null || true  # a fall exits non-zero
walk --robot harsh --robot-seed 11 --steps 20 --json "$out/h2.json" >/dev/null || true
walk --robot harsh --robot-seed 11 --rigid-gears --steps 20 --json "$out/rigid.json"
walk --ground-slope-deg 2 --steps 15 --json "$out/up.json"
walk --ground-slope-deg -2 --steps 15 --json "$out/down.json"
python3 - "$out" <<'PY'
import json, os, sys
d = sys.argv[1]
def load(name):
    r = json.load(open(os.path.join(d, name)))
    r.pop("wall_seconds", None)
    return r
h1, h2 = load("h1.json"), load("h2.json")
assert h1 == h2, "the same harsh seed gave two different walks"
assert h1["robot"]["profile"] == "harsh" and "ground_slope_deg" in h1["robot"], h1["robot"]
print(f"harsh, seed 11, 200 g: {h1['steps_completed']}/20 steps" + (f", fell: {h1['fall_reason']}" if h1["fell"] else ", no fall") +
      " (bit-identical twice)")
for name, label, steps in (("rigid.json", "harsh with rigid gears, seed 11", 20), ("up.json", "ideal robot, +2 deg", 15),
                           ("down.json", "ideal robot, -2 deg", 15)):
    r = load(name)
    print(f"{label}: {r['steps_completed']}/{steps} steps, " + (f"fell: {r['fall_reason']}" if r["fell"] else "no fall") +
          f", steady energy {r['steady_energy_per_step_J']:.1f} J/step")
    assert not r["fell"] and r["steps_completed"] == steps, (label, r["fall_reason"])
PY
