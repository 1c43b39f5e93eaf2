#!/usr/bin/env bash
# tools/replay runs the firmware's core on a SIL log's recorded inputs and finds every COMMAND and
# STEP_DECISION again, bit for bit: the main job's lockstep log, a realistic robot's, a real-time
# run's, one steered by the operator's speed commands (--speed-schedule: the commands are recorded
# in TICK_INPUT), and (inputs inferred from COMMAND, as for an older log) the lockstep one. It fails where it
# must: one bit flipped in one recorded torque is reported at that tick and field; a counterfactual
# replay with the supervisor off first commands differently at the step where the recorded run
# first switched controllers; a missing or non-LCM file, bad options and an unwritable --json exit 2.
set -euo pipefail
root=$1; bin=$2; out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
sil() { "$root/tools/sil" --no-build --log-dir "$out/$1" "${@:2}" > "$out/$1.log" 2>&1 || true; test -s "$out/$1/run.lcmlog"; }
sil ideal --steps 8
sil realistic --steps 8 --robot realistic --robot-seed 2
sil realtime --steps 4 --mode realtime
sil speed --steps 8 --speed-schedule 0:0.5,3:0.8

check() {  # LOG JSON [--realtime] [OPTIONS]: must replay identically, every tick from its recorded inputs unless inferred
  local log=$1 json=$2 lossy=0; shift 2
  if [[ ${1:-} == --realtime ]]; then lossy=1; shift; fi
  "$bin/replay" "$log" --json "$json" "$@" > "$json.txt" || { cat "$json.txt"; echo "replay of $log $* diverged"; exit 1; }
  python3 - "$json" "$lossy" "$@" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
lossy, inferred = sys.argv[2] == "1", "--infer-inputs" in sys.argv[3:]
assert r["identical"] and r["first_divergence"] is None, r
# A real-time recorder on a loaded machine may lose a datagram: every command and tick input it
# kept must match (the lockstep logs are complete: sil_recorder_complete).
missing = r["commands_missing"] if lossy else 0
assert r["commands_compared"] + missing == r["ticks"] > 1000, r
assert r["decisions_compared"] == len(r["recorded_decisions"]) >= 4, r
assert r["ticks_inferred" if inferred else "ticks_exact"] == r["ticks"] or (lossy and r["ticks_exact"] > 0.9 * r["ticks"]), r
print(f"{r['log']}: {r['ticks']} ticks, {r['commands_compared']} commands and {r['decisions_compared']} decisions identical"
      + (" (inputs inferred)" if inferred else "") + (f", {missing} commands not in the log" if missing else ""))
PY
}
check "$out/ideal/run.lcmlog" "$out/ideal.json"
check "$out/realistic/run.lcmlog" "$out/realistic.json"
check "$out/realtime/run.lcmlog" "$out/realtime.json" --realtime
check "$out/speed/run.lcmlog" "$out/speed.json"
python3 - "$out/speed.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
commanded = [d["commanded_speed_mps"] for d in r["recorded_decisions"]]
assert 0.5 in commanded and 0.8 in commanded, commanded  # the commands reached the firmware, and the replay
print(f"speed-commanded log: decisions commanded {sorted(set(commanded))} m/s, replayed identically")
PY
check "$out/ideal/run.lcmlog" "$out/inferred.json" --infer-inputs

# One bit of one recorded torque flipped (COMMAND seq 500, torque[2]): found at that tick and field.
python3 - "$out/ideal/run.lcmlog" "$out/tampered.lcmlog" <<'PY'
import struct, sys
data = bytearray(open(sys.argv[1], "rb").read())
pos, done = 0, False
while pos < len(data) and not done:
    magic, num, ts, clen, dlen = struct.unpack_from(">IqqII", data, pos)
    assert magic == 0xEDA1DA01
    channel = bytes(data[pos + 28:pos + 28 + clen]).decode()
    body = pos + 28 + clen
    # motor_command_t: fingerprint, seq, utime, state_seq, torque[6] (big-endian)
    if channel == "COMMAND" and struct.unpack_from(">q", data, body + 8)[0] == 500:
        data[body + 8 + 24 + 2 * 8 + 7] ^= 1  # the lowest bit of torque[2]
        done = True
    pos = body + dlen
assert done
open(sys.argv[2], "wb").write(data)
PY
set +e
"$bin/replay" "$out/tampered.lcmlog" --json "$out/tampered.json" > "$out/tampered.txt"; tampered=$?
"$bin/replay" "$out/ideal/run.lcmlog" --with "--supervisor off" --json "$out/new/folder/off.json" > "$out/off.txt"; off=$?
"$bin/replay" "$out/ideal/run.lcmlog" --json /dev/full > /dev/null 2>&1; full=$?
"$bin/replay" "$out/no-such.lcmlog" 2> /dev/null; missing=$?
"$bin/replay" "$out/ideal.log" 2> /dev/null; garbage=$?
"$bin/replay" 2> /dev/null; nolog=$?
"$bin/replay" "$out/ideal/run.lcmlog" --bogus 2> /dev/null; bogus=$?
"$bin/replay" "$out/ideal/run.lcmlog" --with "--supervisor nonsense" 2> /dev/null; badwith=$?
set -e
grep "first divergence" "$out/tampered.txt"
cat "$out/off.txt" | tail -n 3
echo "exit codes: tampered $tampered, supervisor off $off, missing $missing, not a log $garbage, no log $nolog, unknown option $bogus, bad firmware option $badwith, --json on a full disk $full"
[[ $tampered == 1 && $off == 1 && $missing == 2 && $garbage == 2 && $nolog == 2 && $bogus == 2 && $badwith == 2 && $full == 2 ]]
python3 - "$out/tampered.json" "$out/new/folder/off.json" <<'PY'
import json, sys
t, off = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
d = t["first_divergence"]
assert (d["tick"], d["message"], d["field"]) == (500, "COMMAND", "torque[2]"), d
assert t["commands_differing"] == 1 and t["decisions_differing"] == 0, t
# Supervisor off: the same commands until the recorded run's first switch, then controller 0 kept.
switch = next(r for r in off["recorded_decisions"] if r["chosen_controller"] != r["previous_controller"])
c = off["first_command_divergence"]
assert c["step"] == switch["step"] and c["sensor_time_s"] == switch["sensor_time_s"], (c, switch)
assert c["field"] == "controller_index" and c["replayed"] == "0", c
assert all(r["chosen_controller"] == 0 for r in off["replayed_decisions"]), off["replayed_decisions"]
print(f"tampered torque found at tick {d['tick']}; supervisor off diverges at step {c['step']} (tick {c['tick']}), "
      f"where the recorded run switched to controller {switch['chosen_controller']}")
PY
