#!/usr/bin/env bash
# Inputs that can restart (issue 13), inside a private network namespace, timed firmware against
# the real-time plant:
#  1. a foreign state (seq 2^62, utime 1e14 us) published mid-walk: dropped and counted as a seq
#     jump, the walk goes on to its last step, no trip;
#  2. the plant killed under the running firmware and a new one started (seq back to 1): the
#     firmware trips on the stale stream, resynchronizes on the new one, is re-armed with
#     firmware-arm and walks the new plant's steps.
# --stale-ms 300: a shared CI machine stalls best-effort processes for tens of ms and, now and
# then, longer (a run with 100 fell at 2.3 s, alone on the machine); these cases are about restarts,
# not the limit, and part 2 still waits 0.5 s after the kill, beyond it. --trip-overruns 50 for the
# same reason (CI once fell at step 5 of part 1 with no stale command; the cause went unrecorded,
# so a failure now prints the firmware's trips and timing).
set -euo pipefail
bin=$1; out=$(mktemp -d)
# Only the script itself cleans up (a forked subshell that ran this trap removed $out under a later check).
trap '[[ $BASHPID == $$ ]] || exit 0; kill -9 $(jobs -p) 2>/dev/null || true; rm -rf "$out"' EXIT

# On a failure, what the firmware saw (trips, drops, timing), so a CI log can tell a trip from a stall.
firmware_view() {
  python3 - "$1" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print({k: s.get(k) for k in ("trips", "last_trip", "armings", "drops", "resyncs", "missed_deadlines", "overruns",
                             "steps", "wakeup_latency_us", "exec_time_us")})
PY
}

# 1. A foreign state mid-walk.
"$bin/firmware" --arm-at-start --stale-ms 300 --trip-overruns 50 --quiet --stats-json "$out/fw1.json" > /dev/null &
fw=$!
sleep 0.3
"$bin/sil-plant" --mode realtime --steps 8 --quiet --json "$out/plant1.json" > /dev/null &
plant=$!
sleep 2
"$bin/foreign-state"
plant_rc=0; wait $plant || plant_rc=$?
kill -INT $fw
wait $fw
if (( plant_rc != 0 )); then
  echo "plant exit $plant_rc"; cat "$out/plant1.json"
  echo "the firmware's view of it:"; firmware_view "$out/fw1.json"; exit 1
fi
python3 - "$out/fw1.json" "$out/plant1.json" <<'PY'
import json, sys
s, p = (json.load(open(f)) for f in sys.argv[1:3])
assert p["steps_completed"] == 8 and not p["fell"], p
assert s["drops"]["seq_jump"] == 1, s["drops"]
# The plant stops publishing after its last step (it waits 100 ms for a last status): one stale
# trip may follow the walk; nothing else may trip, and it was never re-armed.
others = {k: v for k, v in s["trips"].items() if v and k != "stale"}
assert not others and s["trips"]["stale"] <= 1 and s["armings"] == 1, (s["trips"], s["armings"])
print(f"foreign state mid-walk: dropped as seq_jump ({s['drops']['seq_jump']}), 8/8 steps, no fall, no trip")
PY

# 2. Plant killed and a new one started under the running firmware (re-armed with a signed ARM).
"$bin/firmware-keygen" --out "$out/operator.key" > /dev/null
"$bin/firmware" --arm-at-start --stale-ms 300 --trip-overruns 50 --key-file "$out/operator.key" --quiet --stats-json "$out/fw2.json" > /dev/null &
fw=$!
sleep 0.3
"$bin/sil-plant" --mode realtime --steps 1000 --key-file "$out/operator.key" --quiet > /dev/null &
plant=$!
sleep 2
kill -9 $plant
wait $plant 2>/dev/null || true
sleep 0.5
"$bin/firmware-arm" --key-file "$out/operator.key" --repeat 40 --interval-ms 20 &
arm=$!
plant_rc=0; "$bin/sil-plant" --mode realtime --steps 8 --key-file "$out/operator.key" --quiet --json "$out/plant2.json" > /dev/null || plant_rc=$?
wait $arm
kill -INT $fw
wait $fw
if (( plant_rc != 0 )); then
  echo "new plant failed ($plant_rc)"; cat "$out/plant2.json"
  echo "the firmware's view of it:"; firmware_view "$out/fw2.json"; exit 1
fi
python3 - "$out/fw2.json" "$out/plant2.json" <<'PY'
import json, sys
s, p = (json.load(open(f)) for f in sys.argv[1:3])
assert p["steps_completed"] == 8 and not p["fell"], p
assert s["trips"]["stale"] >= 1 and s["resyncs"] == 1 and s["armings"] == 2, (s["trips"], s["resyncs"], s["armings"])
assert s["steps"] >= 8, s["steps"]
print(f"plant restarted: stale trip, resync on the new stream (dropped while proving itself: "
      f"{s['drops']['resyncing']}), re-armed, new plant walked 8/8 steps, no fall")
PY
