#!/usr/bin/env bash
# The operator steers the speed over the bus (issue 23): tools/sil --speed-schedule 0:0.6,2:0.8
# (lockstep, ideal, 250 g) starts the firmware on its speed library at 0.6 m/s and firmware-walk
# sends the signed 0.8 m/s command along the firmware's step decisions. The plant's walked speed
# must reach 0.8 m/s within 3% by the last three of 14 steps, every decision from step 2 on must
# carry the command, and the firmware must have taken the commands. firmware-walk refuses bad usage.
set -euo pipefail
root=$1; bin=$2; out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$root/tools/sil" --no-build --log-dir "$out/run" --steps 14 --speed-schedule 0:0.6,2:0.8 > "$out/sil.txt" 2>&1 \
  || { cat "$out/sil.txt"; exit 1; }
python3 - "$out/run/plant.json" "$out/run/firmware_stats.json" <<'PY'
import json, sys
plant, fw = (json.load(open(p)) for p in sys.argv[1:3])
steps = plant["steps"]
assert len(steps) == 14 and not plant["fell"], (len(steps), plant.get("fell"))
walked = [s["length_m"] / s["duration_s"] for s in steps]
last = walked[-3:]
assert all(abs(v / 0.8 - 1) <= 0.03 for v in last), walked
commanded = {d["step"]: d["commanded_speed_mps"] for d in fw["decisions"]}
assert all(v == 0.8 for k, v in commanded.items() if k >= 2), commanded
assert fw["speed_library"] and fw["speed_commands"] >= 1 and fw["operator_commands"]["accepted"] >= 1, fw["speed_commands"]
print("walked m/s by step: " + " ".join(f"{v:.3f}" for v in walked))
print(f"last three within 3% of 0.8 m/s: {', '.join(f'{v:.3f}' for v in last)}; {fw['speed_commands']} speed commands taken")
PY
set +e
"$bin/firmware-walk" --key-file "$out/run/operator.key" > /dev/null 2>&1; [[ $? -eq 2 ]] || { echo "no --speed/--schedule: not exit 2"; exit 1; }
"$bin/firmware-walk" --key-file "$out/run/operator.key" --schedule 3:0.5 > /dev/null 2>&1; [[ $? -eq 2 ]] || { echo "schedule not from step 0: not exit 2"; exit 1; }
"$bin/firmware-walk" --key-file "$out/nokey" --speed 0.5 > /dev/null 2>&1; [[ $? -eq 1 ]] || { echo "missing key file: not exit 1"; exit 1; }
echo "firmware-walk: usage errors exit 2, a missing key file exits 1"
