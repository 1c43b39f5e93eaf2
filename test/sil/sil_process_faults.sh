#!/usr/bin/env bash
# Process faults, inside a private network namespace:
#  1. kill -9 of the plant: the firmware enters safe mode within --stale-ms and keeps running;
#  2. kill -9 of the firmware: the lockstep plant reports that the firmware stopped answering
#     (exit 5), and the real-time plant zeroes torque on the stale command (counted);
#  3. restart of the firmware while the lockstep plant waits: the plant re-sends the waiting
#     state, the new firmware answers it and the walk goes on to the last step.
set -euo pipefail
bin=$1; out=$(mktemp -d)
# Only the script itself cleans up (a forked subshell that ran this trap removed $out under a later check).
trap '[[ $BASHPID == $$ ]] || exit 0; kill -9 $(jobs -p) 2>/dev/null || true; rm -rf "$out"' EXIT

# 1. Plant dies under a running timed firmware.
# --stale-ms 200 (the SIL's limits, docs/safety.md): with 20 a best-effort firmware on the loaded
# 2-core machine (load 7-8: wake-up latency up to 79 ms) tripped within 0.5 s and the plant fell and
# exited before the kill this case is about.
"$bin/firmware" --arm-at-start --stale-ms 200 --quiet --stats-json "$out/fw1.json" > /dev/null &
fw=$!
"$bin/sil-plant" --mode realtime --steps 100 --command-stale-ms 200 --quiet > /dev/null &
plant=$!
sleep 2
kill -9 $plant 2>/dev/null || echo "plant had already stopped before the kill"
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
"$bin/firmware" --clock lockstep --arm-at-start --quiet > /dev/null &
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

# 2b. Firmware dies under a real-time plant: every later tick runs on zero torque, counted.
# --stale-ms 200: a 20-30 ms stall of a loaded VM must not trip (and latch) the firmware before
# the kill this case is about (a stale trip then fells the robot before 1.5 s: 0 stale ticks).
"$bin/firmware" --arm-at-start --stale-ms 200 --quiet > /dev/null &
fw=$!
sleep 0.3
set +e
"$bin/sil-plant" --mode realtime --steps 100 --duration 4 --quiet --json "$out/plant2b.json" > /dev/null &
plant=$!
sleep 1.5
kill -9 $fw
wait $plant
set -e
python3 - "$out/plant2b.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
assert p["stale_command_ticks"] > 100, p["stale_command_ticks"]
print(f"firmware killed under the real-time plant: {p['stale_command_ticks']} ticks on zero torque, "
      f"{p['steps_completed']} steps, fell: {p['fall_reason']}")
PY

# 3. Firmware restarted while the lockstep plant waits for its command.
"$bin/firmware" --clock lockstep --arm-at-start --quiet > /dev/null &
fw=$!
sleep 0.3
# 40 steps: a lockstep walk runs at up to ~5x real time, and 12 steps could end before the kill.
"$bin/sil-plant" --steps 40 --command-timeout 10 --quiet --json "$out/plant3.json" > "$out/plant3.txt" &
plant=$!
sleep 1.5
kill -9 $fw
wait $fw 2>/dev/null || true
sleep 0.5
"$bin/firmware" --clock lockstep --arm-at-start --quiet > /dev/null &
fw=$!
wait $plant || { cat "$out/plant3.txt"; exit 1; }
kill -INT $fw
wait $fw || true
python3 - "$out/plant3.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
assert p["steps_completed"] == 40 and not p["fell"] and p["firmware_lost"] is None, p
assert p["states_republished"] >= 1 and p["longest_command_wait_s"] > 0.4, p
print(f"firmware restarted while the plant waited {p['longest_command_wait_s']:.2f} s: "
      f"state re-sent {p['states_republished']} time(s), 40/40 steps, no fall")
PY
