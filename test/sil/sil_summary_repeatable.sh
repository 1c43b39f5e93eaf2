#!/usr/bin/env bash
# tools/sil's per-step table comes from the firmware's decision records (STEP_DECISION, one per
# step with its step index), not from whichever status message arrived last: two identical
# lockstep runs print identical tables, and each step's controller is the one its decision chose.
set -euo pipefail
root=$1; out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for run in 1 2; do
  "$root/tools/sil" --no-build --steps 10 --payload-kg 0.25 --supervisor bracket --log-dir "$out/r$run" --json "$out/r$run.json" > "$out/r$run.log"
  sed -n '/^step  true g/,/^steps walked/p' "$out/r$run.log" > "$out/t$run.txt"
done
cat "$out/t1.txt"
diff "$out/t1.txt" "$out/t2.txt" || { echo "the tables of two identical lockstep runs differ"; exit 1; }
python3 - "$out/r1.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
decisions = {d["step"]: d for d in r["firmware_stats"]["decisions"]}
assert r["steps_completed"] == 10, r["steps_completed"]
for s in r["steps"]:
    d = decisions[s["k"]]  # the decision taken at the start of this step
    assert d["chosen_controller"] == s["controller_index"], (s["k"], d, s["controller_index"])
assert sum(1 for d in decisions.values() if d["candidate_count"] > 0) >= 9
print("two lockstep runs: identical tables; every step walked with the controller its decision chose")
PY
