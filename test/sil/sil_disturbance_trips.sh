#!/usr/bin/env bash
# The firmware's fall and missed-touchdown trips against the ODE plant over LCM (lockstep, so the
# runs are deterministic), inside a private network namespace:
#  1. a push (1500 N backward on the torso for 50 ms at 3 s) knocks the robot over: with the
#     saturation trip at 1 s (at its default of 100 ms it fires first, the controller fighting
#     the fall) the first trip is `fall`, while the plant's robot is still up;
#  2. a hole in the ground (0.6 m from x = 3 m) where the swing foot should land: with the
#     saturation trip at 1 s and the phase limit at s > 1.2 the first trip is `missed_touchdown`;
#  3. both with the default limits: a trip fires (latching safe mode) before the plant's fall.
# docs/faults.md has the rows; docs/safety.md the thresholds.
set -euo pipefail
bin=$1; out=$(mktemp -d)
trap '[[ $BASHPID == $$ ]] || exit 0; kill -9 $(jobs -p) 2>/dev/null || true; rm -rf "$out"' EXIT

run() {  # run NAME "PLANT ARGS" "FIRMWARE ARGS"
  "$bin/firmware" --clock lockstep --arm-at-start --supervisor bracket --quiet --stats-json "$out/$1-fw.json" $3 > /dev/null &
  local fw=$!
  sleep 0.3
  set +e
  "$bin/sil-plant" --steps 15 --payload-kg 0.25 --falls-only --quiet --json "$out/$1-plant.json" $2 > "$out/$1-plant.txt"
  local rc=$?
  set -e
  kill -INT $fw
  wait $fw || true
  [[ $rc -eq 3 ]] || { echo "$1: plant exit code $rc, expected 3 (a fall)"; cat "$out/$1-plant.txt"; exit 1; }
}

check() {  # check NAME FIRST_TRIP|any
  python3 - "$out/$1-fw.json" "$out/$1-plant.json" "$1" "$2" <<'PY'
import json, sys
fw, plant, name, want = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), sys.argv[3], sys.argv[4]
trips = {k: v for k, v in fw["trips"].items() if v}
print(f"{name}: plant {plant['steps_completed']} steps, '{plant['fall_reason']}' at {plant['fall_time_s']:.3f} s; "
      f"firmware trips {trips}, first {fw['first_trip']}, safe-mode entries {fw['safe_mode_entries']}, "
      f"margins {fw['trip_margins']}, first trip at sensor time {fw['first_trip_sensor_time_s']}")
assert plant["fell"], plant
assert fw["first_trip"] != "none" and fw["final_mode_name"] == "safe", fw
assert fw["first_trip"] not in ("stale", "receive_error", "overrun", "clock_error"), fw["first_trip"]
if want != "any":
    assert fw["trips"][want] >= 1 and fw["first_trip"] == want, (want, trips, fw["first_trip"])
PY
}

push="--push-at-s 3 --push-N -1500 --push-ms 50"
hole="--hole-at-m 3 --hole-width-m 0.6"
run push "$push" "--trip-saturation-ms 1000"
check push fall
run hole "$hole" "--trip-saturation-ms 1000 --trip-phase 1.2"
check hole missed_touchdown
run push-default "$push" ""
check push-default any
run hole-default "$hole" ""
check hole-default any
