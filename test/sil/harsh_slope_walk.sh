#!/usr/bin/env bash
# The harsh robot on slopes with --ground-slope auto (the slope estimated from the toe line once
# the IMU offset is known, taken off it beyond 0.5 degrees; docs/robustness.md, "Slopes and
# steps"; the default stays level). Robot seeds 41 and 42 (chosen before they were run; not
# among any document's seeds), 200 and 120 g, no robot file (the offset is learned at the level
# start), bracket, the firmware's own state estimate:
# - +3 degrees, 20 steps: no fall. With the level assumption (the default; on main all 32
#   walks of issue 20's 16 harsh robots fell, at step 2 or before) the firmware takes the slope for
#   a pitch offset, leans back and scuffs; that walk must still fall here, or this test would not
#   tell the two apart.
# - -3 degrees, 20 steps: no fall.
# - flat ground, 12 steps: the harsh robot does not fall; the realistic robot's auto walk is its
#   level walk bit for bit (its estimate stays inside the band; the harsh IMU's touchdown vibration
#   and drift take single touchdowns beyond it, so the harsh walks may differ).
# +-1 cm height steps are not solved, so not walked here: docs/robustness.md says which fall and why.
set -euo pipefail
bin=$1; out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
walk() {
  "$bin/walk" --plant ode --robot harsh --supervisor bracket --estimation estimated --quiet "$@" >/dev/null || true
}
for robot in "41 0.2" "42 0.12"; do
  set -- $robot
  common=(--robot-seed "$1" --payload-kg "$2" --ground-step-m 0)
  walk "${common[@]}" --ground-slope-deg 3 --steps 20 --ground-slope auto --json "$out/up-$1.json"
  walk "${common[@]}" --ground-slope-deg 3 --steps 20 --ground-slope level --json "$out/up-level-$1.json"
  walk "${common[@]}" --ground-slope-deg -3 --steps 20 --ground-slope auto --json "$out/down-$1.json"
  walk "${common[@]}" --ground-slope-deg 0 --steps 12 --ground-slope auto --json "$out/flat-$1.json"
  realistic=(--robot realistic --robot-seed "$1" --payload-kg "$2" --steps 12)
  walk "${realistic[@]}" --ground-slope auto --json "$out/flat-realistic-$1.json"
  walk "${realistic[@]}" --ground-slope level --json "$out/flat-realistic-level-$1.json"
done
python3 - "$out" <<'PY'
import json, os, sys
d = sys.argv[1]
def load(name):
    r = json.load(open(os.path.join(d, name)))
    r.pop("wall_seconds", None)
    return r
def said(r):
    return f"{r['steps_completed']}/{r['steps_requested']} steps, " + (f"fell: {r['fall_reason']}" if r["fell"] else "no fall")
for seed in ("41", "42"):
    up, level, down = load(f"up-{seed}.json"), load(f"up-level-{seed}.json"), load(f"down-{seed}.json")
    print(f"harsh {seed}, +3 deg: auto {said(up)}; level {said(level)}; -3 deg: auto {said(down)}")
    assert up["robot"]["ground_slope_deg"] == 3 and down["robot"]["ground_slope_deg"] == -3, seed
    assert not up["fell"] and up["steps_completed"] == 20, (seed, up["fall_reason"])
    assert level["fell"], f"{seed}: the level assumption walked +3 degrees; the test no longer tells them apart"
    assert not down["fell"] and down["steps_completed"] == 20, (seed, down["fall_reason"])
    flat = load(f"flat-{seed}.json")
    assert not flat["fell"], (seed, flat["fall_reason"])
    realistic, realistic_level = load(f"flat-realistic-{seed}.json"), load(f"flat-realistic-level-{seed}.json")
    assert realistic["robot"]["profile"] == "realistic" and not realistic["fell"], seed
    assert realistic == realistic_level, f"{seed}: on flat ground the realistic robot's auto is not its level walk"
PY
