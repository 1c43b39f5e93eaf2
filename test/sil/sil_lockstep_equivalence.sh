#!/usr/bin/env bash
# The lockstep ODE plant and the firmware binary over LCM walk exactly like `walk --plant ode`
# in one process: the same per-step energy, duration and controller, bit for bit. Also with the
# realistic robot profile and the same seed (sensors, the firmware's state estimate and all): the
# profile is deterministic per seed on both paths, and the paths agree.
set -euo pipefail
root=$1; bin=$2; out=$(mktemp -d)
"$root/tools/sil" --no-build --ramp-ms 0 --steps 12 --payload-kg 0.25 --supervisor bracket --log-dir "$out" --json "$out/sil.json" > "$out/sil.log"
"$bin/walk" --plant ode --supervisor bracket --payload-kg 0.25 --steps 12 --quiet --json "$out/walk.json" > /dev/null
python3 - "$out/sil.json" "$out/walk.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["steps_completed"] == b["steps_completed"] == 12, (a["steps_completed"], b["steps_completed"])
worst = 0.0
for x, y in zip(a["steps"], b["steps"]):
    assert x["controller_index"] == y["controller_index"], (x["k"], x["controller_index"], y["controller_index"])
    for key in ("energy_J", "duration_s", "length_m"):
        worst = max(worst, abs(x[key] - y[key]))
print(f"lockstep over LCM vs in-process: 12 steps, worst difference {worst:.3e}")
assert worst <= 1e-9, worst
PY
robot=(--robot realistic --robot-seed 3)
"$root/tools/sil" --no-build --ramp-ms 0 --steps 8 --payload-kg 0.25 --supervisor bracket "${robot[@]}" --log-dir "$out/r" --json "$out/sil_r.json" > "$out/sil_r.log"
"$bin/walk" --plant ode --supervisor bracket --payload-kg 0.25 --steps 8 "${robot[@]}" --quiet --json "$out/walk_r.json" > /dev/null
python3 "$root/test/support/same_walk.py" "$out/sil_r.json" "$out/walk_r.json" 8 "realistic robot, seed 3"
# lcm-log-csv exports the raw sensors and the truth the estimator will be scored against.
if [[ -s "$out/r/run.lcmlog" ]]; then
  mkdir -p "$out/csv"
  "$bin/lcm-log-csv" "$out/r/run.lcmlog" "$out/csv" > /dev/null
  python3 - "$out/csv" "$out/sil_r.json" <<'PY'
import csv, json, sys
state = list(csv.DictReader(open(sys.argv[1] + "/STATE.csv")))
truth = list(csv.DictReader(open(sys.argv[1] + "/PLANT_TRUTH.csv")))
robot = json.load(open(sys.argv[2]))["robot"]
assert state and truth
assert all(r["has_joint_velocity"] == "0" for r in state), "realistic: no joint velocities on the bus"
for key in ("imu_pitch", "gyro_pitch_rate", "accel_x", "accel_z"):
    assert len({r[key] for r in state}) > 100, key
offset = float(truth[0]["imu_mounting_offset"])
assert abs(offset - robot["imu_offset_rad"]) <= 1e-6 * max(1e-3, abs(offset)), (offset, robot["imu_offset_rad"])
assert all(abs(float(r["gyro_bias"])) <= 0.005 + 1e-3 for r in truth)
print(f"lcm-log-csv: {len(state)} states, {len(truth)} truth rows, mounting offset {offset:.6f} rad as drawn")
PY
fi
rm -rf "$out"
