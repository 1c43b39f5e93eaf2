#!/usr/bin/env bash
# A short walk of the robot as it is (--robot realistic, seed 1) at 250 g with the bracket
# supervisor, in one process: the firmware estimates its own state from raw sensors and must not
# fall, must have the 250 g controller in the loop from step 6 on, and estimate within 25 g.
# Twenty steps, one seed: a smoke test; the rates over seeds are tools/realistic-sweep's
# (docs/estimation.md).
set -euo pipefail
bin=$1; out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$bin/walk" --plant ode --robot realistic --robot-seed 1 --payload-kg 0.25 --supervisor bracket --steps 20 --quiet --json "$out/walk.json"
python3 - "$out/walk.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert not r["fell"] and r["steps_completed"] == 20, (r["fell"], r.get("fall_reason"), r["steps_completed"])
late = [s for s in r["steps"] if s["k"] >= 6]
wrong = [(s["k"], s["controller_payload_kg"]) for s in late if abs(s["controller_payload_kg"] - 0.25) > 1e-9]
errors = sorted(abs(s["p_hat_kg"] - 0.25) for s in late if s.get("p_hat_kg", -1) >= 0)
median = errors[len(errors) // 2]
print(f"realistic walk, seed 1, 250 g: 20/20 steps, controller 250 g in {len(late) - len(wrong)}/{len(late)} steps "
      f"from step 6, median |p_hat - p*| {1e3 * median:.1f} g")
assert not wrong, wrong
assert median <= 0.025, median
PY
