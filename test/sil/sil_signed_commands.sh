#!/usr/bin/env bash
# Only the operator may arm, disarm or steer (issue 25), inside a private network namespace, real time and
# lockstep: the firmware (armed at start, with a fresh key, walking its speed library at 0.6 m/s) walks 20 steps
# (60 in lockstep) on the ODE plant. 1.5 s in, foreign-command (no key) listens on ARM and WALK_COMMAND while the
# genuine firmware-arm sends 5 signed ARMs and firmware-walk 5 signed speed commands of 0.6 m/s,
# then publishes forged ARMs and DISARMs (unsigned, old format, zero MAC, its own key under the
# genuine id and under its own id, far-future) and forged 0.9 m/s speed commands (unsigned, its own key,
# its own key id), and replays every captured genuine command as is and with one bit flipped. The walk
# must go on to its last step: no disarm trip, never re-armed, the speed commanded never other than
# 0.6 m/s, the 10 genuine commands accepted, and every forged or replayed message counted as rejected, by reason.
# The plant signs its states with the same key; three forged states go in too (foreign-state): one
# of its own (seq 2^62) and a plausible successor of a genuine state (seq + 1, utime + 1 ms, which
# the validator alone would take), both unsigned, and that successor signed with a foreign key:
# all three dropped as unauthenticated, by reason.
set -euo pipefail
bin=$1; out=$(mktemp -d)
trap '[[ $BASHPID == $$ ]] || exit 0; kill -9 $(jobs -p) 2>/dev/null || true; rm -rf "$out"' EXIT
"$bin/firmware-keygen" --out "$out/operator.key" > /dev/null
"$bin/firmware-keygen" --out "$out/foreign.key" > /dev/null  # the same key id 1, another secret
. "$(dirname "${BASH_SOURCE[0]}")/../../tools/pylib/common.sh"  # default_lcm_url (lcmtypes/channels.h)
url=$default_lcm_url

run() {  # run MODE
  local mode=$1 fw_clock=() steps=20
  # Real time: the allowances of sil_input_restarts (a shared CI machine stalls best-effort processes).
  # Lockstep runs as fast as the two processes can: on a quiet machine 20 steps ended before the
  # forgeries were sent (20 steps took 2.2 s), so it walks 60.
  [[ $mode == lockstep ]] && fw_clock=(--clock lockstep) steps=60 || fw_clock=(--stale-ms 300 --trip-overruns 50)
  # A 10 s window: the replays must be rejected as replays, not by the clock window (a unit test's).
  "$bin/firmware" "${fw_clock[@]}" --arm-at-start --key-file "$out/operator.key" --command-window-ms 10000 --speed 0.6 --quiet \
    --stats-json "$out/$mode-fw.json" > /dev/null &
  local fw=$!
  sleep 0.3
  "$bin/sil-plant" --mode "$mode" --steps "$steps" --key-file "$out/operator.key" --quiet --json "$out/$mode-plant.json" > /dev/null &
  local plant=$!
  sleep 1.5
  "$bin/foreign-command" --capture-s 1 --count 5 > "$out/$mode-foreign.json" &
  local foreign=$!
  sleep 0.2
  "$bin/firmware-arm" --key-file "$out/operator.key" --repeat 5 --interval-ms 20
  "$bin/firmware-walk" --key-file "$out/operator.key" --sender-id 2 --speed 0.6 --repeat 5 --interval-ms 20
  wait $foreign
  "$bin/foreign-state" "$url" > /dev/null
  "$bin/foreign-state" "$url" --jump next > /dev/null
  "$bin/foreign-state" "$url" --jump next --key-file "$out/foreign.key" > /dev/null
  local midwalk=1
  kill -0 $plant 2>/dev/null || midwalk=0
  local plant_rc=0
  wait $plant || plant_rc=$?
  kill -INT $fw
  wait $fw
  python3 - "$out/$mode-fw.json" "$out/$mode-plant.json" "$out/$mode-foreign.json" "$mode" "$plant_rc" "$midwalk" "$steps" <<'PY'
import json, sys
s, p, f = (json.load(open(x)) for x in sys.argv[1:4])
mode, plant_rc, midwalk, steps = sys.argv[4], int(sys.argv[5]), sys.argv[6] == "1", int(sys.argv[7])
cmds = s["operator_commands"]
view = {k: s.get(k) for k in ("trips", "armings", "arms_ignored", "operator_commands", "steps")}
assert plant_rc == 0 and p["steps_completed"] == steps and not p["fell"], (plant_rc, p.get("steps_completed"), view)
assert midwalk, "the forgeries ended after the walk: not a test of walking through them"
assert f["captured"] == 5 and f["captured_walk"] == 5, f
assert s["trips"]["disarm"] == 0 and s["armings"] == 1, view
# Never steered: the genuine 0.6 m/s taken 5 times, the forged 0.9 never, in no step's decision.
assert s["speed_commands"] == 5 and s["commanded_speed_mps"] == 0.6, (s["speed_commands"], s["commanded_speed_mps"])
assert all(d["commanded_speed_mps"] == 0.6 for d in s["decisions"]), [d["commanded_speed_mps"] for d in s["decisions"]]
others = {k: v for k, v in s["trips"].items() if v and k != "stale"}
assert not others and s["trips"]["stale"] <= 1, view  # one stale trip may follow the plant's last step
assert cmds["accepted"] == 10 and s["arms_ignored"] == 5, view  # the genuine ARMs, while walking: ignored
rejected = sum(v for k, v in cmds.items() if k != "accepted")
assert rejected == f["sent"], (rejected, f)
for reason, n in f["expected"].items():
    assert cmds[reason] == n, (reason, cmds, f)
st = s["state_auth"]
assert s["states_signed"] and st["unknown_key"] == 2 and st["bad_signature"] == 1, st
assert sum(v for k, v in st.items() if k != "accepted") == 3 and s["drops"]["unauthenticated"] == 3, (st, s["drops"])
assert st["accepted"] >= s["valid_states"] > 0, (st, s["valid_states"])
print(f"{mode}: {steps}/{steps} steps, no fall, no disarm, armed once, speed never other than 0.6 m/s; "
      f"{f['sent']} forged or replayed commands mid-walk, "
      f"all rejected: " + ", ".join(f"{k} {v}" for k, v in cmds.items() if v and k != "accepted") +
      f"; the 5 genuine ARMs (ignored: already walking) and 5 speed commands accepted; signed states: {st['accepted']} accepted, "
      f"3 forged dropped (unknown_key {st['unknown_key']}, bad_signature {st['bad_signature']})")
PY
}

run realtime
run lockstep
