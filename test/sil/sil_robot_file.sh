#!/usr/bin/env bash
# A user's path, commission then walk, over the LCM harness: tools/commission writes a robot file
# for a realistic robot; tools/sil walks that robot with it, and the firmware's statistics and
# SUPERVISOR_STATUS name the file's hash. A file for another model is refused: the firmware exits
# 5 and tools/sil reports the failed process (exit 4). Runs inside the private network namespace.
set -euo pipefail
bin=$1; root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd); out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$bin/commission" --robot realistic --robot-seed 77 --steps 25 --out "$out/robot.toml" > "$out/commission.txt" 2>&1 ||
  { cat "$out/commission.txt"; exit 1; }
build=$(dirname "$bin")
BUILD_DIR=$build "$root/tools/sil" --no-build --build-dir "$build" --robot realistic --robot-seed 77 --robot-file "$out/robot.toml" \
  --steps 8 --payload-kg 0.15 --log-dir "$out/run" --json "$out/run.json" > "$out/sil.txt"
python3 - "$out/run.json" "$out/robot.toml" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
text = open(sys.argv[2], "rb").read()
h = 14695981039346656037
for b in text:
    h = ((h ^ b) * 1099511628211) % (1 << 64)
stats = r["firmware_stats"]
assert not r["fell"], r.get("fall_reason")
assert stats["robot_file_hash"] == f"{h:016x}", (stats["robot_file_hash"], f"{h:016x}")
print(f"sil with robot file: {r['steps_completed']} steps, firmware names the file {stats['robot_file_hash']}, "
      f"mismatch {stats['robot_file_mismatch']}")
assert stats["robot_file_mismatch"] is False
PY
sed 's/^model_hash = ".*"/model_hash = "0123456789abcdef"/' "$out/robot.toml" > "$out/other.toml"
set +e
BUILD_DIR=$build "$root/tools/sil" --no-build --build-dir "$build" --robot realistic --robot-seed 77 --robot-file "$out/other.toml" \
  --steps 8 --log-dir "$out/run2" > "$out/sil2.txt" 2>&1
rc=$?
set -e
grep -q "not this firmware's model" "$out/sil2.txt" || { cat "$out/sil2.txt"; echo "the refusal's reason is missing"; exit 1; }
[[ $rc -eq 4 ]] || { cat "$out/sil2.txt"; echo "tools/sil exit $rc, expected 4 (a process failed)"; exit 1; }
echo "robot file of another model: refused (tools/sil exit $rc)"
