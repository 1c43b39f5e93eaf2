#!/usr/bin/env bash
# Process faults, inside a private network namespace:
#  1. kill -9 of the plant: the firmware enters safe mode within --stale-ms and keeps running;
#  2. kill -9 of the firmware: the lockstep plant reports that the firmware stopped answering
#     (exit 5), and the real-time plant zeroes torque on the stale command (counted).
set -euo pipefail
bin=$1; out=$(mktemp -d)
trap 'kill -9 $(jobs -p) 2>/dev/null || true; rm -rf "$out"' EXIT

# 1. Plant dies under a running timed firmware.
"$bin/firmware" --stale-ms 20 --quiet --stats-json "$out/fw1.json" > /dev/null &
fw=$!
"$bin/sil-plant" --mode realtime --steps 100 --quiet > /dev/null &
plant=$!
sleep 2
kill -9 $plant
sleep 0.5
kill -0 $fw  # still running
kill -INT $fw
wait $fw
python3 - "$out/fw1.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["safe_mode_entries"] >= 1 and s["final_mode"] == 2, s
assert s["valid_states"] > 1000, s
print(f"plant killed: firmware in safe mode (entries {s['safe_mode_entries']}), {s['ticks']} ticks, kept running")
PY

# 2. Firmware dies under a lockstep plant.
"$bin/firmware" --clock lockstep --quiet > /dev/null &
fw=$!
sleep 0.3
set +e
"$bin/sil-plant" --steps 200 --command-timeout 0.5 --quiet > "$out/plant2.txt" &
plant=$!
sleep 1.5
kill -9 $fw
wait $plant
rc=$?
set -e
grep -q "FIRMWARE LOST" "$out/plant2.txt" || { cat "$out/plant2.txt"; exit 1; }
[[ $rc -eq 5 ]] || { echo "plant exit code $rc, expected 5"; exit 1; }
echo "firmware killed: lockstep plant exit 5, '$(grep -o 'FIRMWARE LOST.*' "$out/plant2.txt")'"
