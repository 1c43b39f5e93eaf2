#!/usr/bin/env bash
# The SIL's bus recorder (lcm-record) keeps every message of a lockstep run: each state the plant
# sent, each truth message, each command the firmware sent, in order, in lcm-logger's format (read
# back here by lcm-log-csv). And it fails loudly: usage 2, an unwritable file or a bad bus 1.
set -euo pipefail
root=$1; bin=$2; out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$root/tools/sil" --no-build --steps 6 --log-dir "$out" --json "$out/sil.json" > "$out/sil.log"
mkdir -p "$out/csv"
"$bin/lcm-log-csv" "$out/run.lcmlog" "$out/csv" > /dev/null
python3 - "$out/csv" "$out/plant.json" "$out/firmware_stats.json" <<'PY'
import csv, json, sys
rows = lambda name: list(csv.DictReader(open(f"{sys.argv[1]}/{name}.csv")))
plant, fw = json.load(open(sys.argv[2])), json.load(open(sys.argv[3]))
state, truth, command = rows("STATE"), rows("PLANT_TRUTH"), rows("COMMAND")
seqs = [int(r["seq"]) for r in state]
# A state the firmware did not answer within 100 ms is sent again (same seq): every copy is logged.
unique = [q for i, q in enumerate(seqs) if i == 0 or q != seqs[i - 1]]
assert unique == list(range(1, len(unique) + 1)), "states missing or out of order in the log"
assert len(state) == plant["states_sent"], (len(state), plant["states_sent"])
assert len(seqs) - len(unique) == plant["states_republished"], (len(seqs) - len(unique), plant["states_republished"])
assert len(truth) == len(unique) + 1, (len(truth), len(unique))  # one a tick, and the final state's
assert len(command) == fw["commands_sent"], (len(command), fw["commands_sent"])
print(f"lcm-record: all {len(state)} states ({plant['states_republished']} sent again), {len(truth)} truth messages "
      f"and {len(command)} commands of the run logged")
PY
set +e
"$bin/lcm-record" > /dev/null 2>&1; usage=$?
"$bin/lcm-record" --bogus --log x.log > /dev/null 2>&1; bogus=$?
"$bin/lcm-record" --log "$out/no/such/dir/x.log" 2> /dev/null; unwritable=$?
"$bin/lcm-record" --lcm-url "nosuchprovider://" --log "$out/x.log" 2> /dev/null; badurl=$?
"$bin/lcm-record" --channel "(" --log "$out/x.log" 2> /dev/null; badregex=$?
set -e
echo "exit codes: no file $usage, unknown option $bogus, unwritable $unwritable, bad URL $badurl, bad regex $badregex"
[[ $usage == 2 && $bogus == 2 && $unwritable == 1 && $badurl == 1 && $badregex == 1 ]]
