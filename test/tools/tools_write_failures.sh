#!/usr/bin/env bash
# No tool exits 0 after a failed write: every C++ binary that writes files creates the folders of
# its output paths, and exits non-zero (with a message) when a folder cannot be made (a path
# under a regular file) or the write itself fails (/dev/full, or a symlink to it: the open
# succeeds, the data is lost at the flush). Python tools: test_python_outputs.py, and tools/sil here.
set -euo pipefail
bin=$1; root=$2; out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
touch "$out/file"
fails=0
expect() {  # WANT(0|fail) LABEL COMMAND...: run it, check its exit code
  local want=$1 label=$2; shift 2
  set +e; "$@" > "$out/last.out" 2> "$out/last.err"; local rc=$?; set -e
  if [[ $want == 0 && $rc != 0 ]] || [[ $want == fail && ( $rc == 0 ) ]]; then
    echo "FAIL $label: exit $rc (want $want)"; cat "$out/last.err"; fails=$((fails + 1))
  else
    echo "ok   $label: exit $rc $(head -c 150 "$out/last.err" | tr '\n' ' ')"
  fi
}
exists() { [[ -s $1 ]] || { echo "FAIL: $1 not written"; fails=$((fails + 1)); }; }

# lcm-log-csv: a log of three valid states (the fuzz corpus' encodings) in lcm-logger's format.
python3 - "$root/test/fuzz_corpus/valid_gait0_left" "$out/states.lcmlog" <<'PY'
import struct, sys
msg = open(sys.argv[1], "rb").read()
with open(sys.argv[2], "wb") as f:
    for i in range(3):
        f.write(struct.pack(">IqqII", 0xEDA1DA01, i, 1000 * i, 5, len(msg)) + b"STATE" + msg)
PY
expect 0 "lcm-log-csv into a new folder" "$bin/lcm-log-csv" "$out/states.lcmlog" "$out/csv/new"
exists "$out/csv/new/STATE.csv"
[[ $(wc -l < "$out/csv/new/STATE.csv") == 4 ]] || { echo "FAIL: STATE.csv should have a header and 3 rows"; fails=$((fails + 1)); }
expect fail "lcm-log-csv under a file" "$bin/lcm-log-csv" "$out/states.lcmlog" "$out/file/csv"
mkdir -p "$out/full" && ln -s /dev/full "$out/full/STATE.csv"
expect fail "lcm-log-csv onto a full disk" "$bin/lcm-log-csv" "$out/states.lcmlog" "$out/full"
expect fail "lcm-log-csv of a missing log" "$bin/lcm-log-csv" "$out/none.lcmlog" "$out/csv2"

expect 0 "walk --json --trace into new folders" "$bin/walk" --plant reference --steps 1 --json "$out/w/a/walk.json" --trace "$out/w/b/trace.csv"
exists "$out/w/a/walk.json"; exists "$out/w/b/trace.csv"
expect fail "walk --json under a file" "$bin/walk" --plant reference --steps 1 --json "$out/file/walk.json"
expect fail "walk --json onto a full disk" "$bin/walk" --plant reference --steps 1 --json /dev/full
expect fail "walk --trace onto a full disk" "$bin/walk" --plant reference --steps 1 --trace /dev/full

expect 0 "campaign --json --markdown into new folders" "$bin/campaign" energy --masses-g 100 --modes bracket --steps 2 --json "$out/c/a/e.json" --markdown "$out/c/b/e.md"
exists "$out/c/a/e.json"; exists "$out/c/b/e.md"
expect fail "campaign --json onto a full disk" "$bin/campaign" energy --masses-g 100 --modes bracket --steps 2 --json /dev/full
expect fail "campaign --markdown under a file" "$bin/campaign" energy --masses-g 100 --modes bracket --steps 2 --markdown "$out/file/e.md"

expect 0 "cross-mass --json into a new folder" "$bin/cross-mass" --steps 1 --json "$out/x/a/cm.json"
exists "$out/x/a/cm.json"
expect fail "cross-mass --json onto a full disk" "$bin/cross-mass" --steps 1 --json /dev/full

expect 0 "gain-library-header into a new folder" "$bin/gain-library-header" --out "$out/g/a/lib.h" "$root"/gains/gait_*.json
exists "$out/g/a/lib.h"
expect fail "gain-library-header onto a full disk" "$bin/gain-library-header" --out /dev/full "$root"/gains/gait_*.json
expect fail "hzd-design under a file (before designing)" "$bin/hzd-design" --payload-kg 0.2 --out "$out/file/g.json" --quiet

expect 0 "export-urdf" "$bin/export-urdf" --payload-kg 0.25
expect fail "export-urdf onto a full disk" sh -c "'$bin/export-urdf' --payload-kg 0.25 > /dev/full"

# sil-plant and firmware without a partner on memq:// (in-process bus): short, then the report.
set +e; "$bin/sil-plant" --lcm-url memq:// --steps 1 --command-timeout 0.2 --json "$out/p/a/plant.json" > /dev/null 2>&1; rc=$?; set -e
[[ $rc == 5 ]] && exists "$out/p/a/plant.json" || { echo "FAIL sil-plant: exit $rc, want 5 and a report"; fails=$((fails + 1)); }
expect fail "sil-plant --json onto a full disk" "$bin/sil-plant" --lcm-url memq:// --steps 1 --command-timeout 0.2 --json /dev/full
set +e; "$bin/sil-plant" --lcm-url memq:// --steps 1 --command-timeout 0.2 --json /dev/full > /dev/null 2>&1; rc=$?; set -e
[[ $rc == 1 ]] || { echo "FAIL sil-plant onto a full disk: exit $rc, want 1 (not its walk's 5)"; fails=$((fails + 1)); }
expect 0 "firmware --stats-json into a new folder" "$bin/firmware" --lcm-url memq:// --duration 0.05 --quiet --stats-json "$out/f/a/stats.json"
exists "$out/f/a/stats.json"
expect fail "firmware --stats-json onto a full disk" "$bin/firmware" --lcm-url memq:// --duration 0.05 --quiet --stats-json /dev/full

# A Python tool end to end: tools/sil's --json (through tools/pylib/outputs.py).
expect 0 "tools/sil --json into a new folder" "$root/tools/sil" --no-build --steps 1 --log-dir "$out/sil/run" --json "$out/sil/a/sil.json"
exists "$out/sil/a/sil.json"
expect fail "tools/sil --json onto a full disk" "$root/tools/sil" --no-build --steps 1 --log-dir "$out/sil/run2" --json /dev/full

echo "$fails failure(s)"
[[ $fails == 0 ]]
