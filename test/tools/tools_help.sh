#!/usr/bin/env bash
# Every executable directly in tools/ answers --help with exit code 0 and a text that lists its
# exit codes ("Exit codes"); the Python ones exit 2 on an unknown option (argparse), before doing
# anything; and tools/biped reaches every one of them. Usage: tools_help.sh ROOT
set -uo pipefail
root=${1:?usage: tools_help.sh ROOT}
fail=0
n=0
# The scripts tools/biped dispatches to, one a line.
biped_help=$(python3 - "$root/tools/biped" <<'PY'
import importlib.machinery, sys
biped = importlib.machinery.SourceFileLoader("biped", sys.argv[1]).load_module()
for what, entry in biped.COMMANDS.values():
    print("\n".join(script for script, _ in entry.values()) if isinstance(entry, dict) else what)
PY
)
for f in "$root"/tools/*; do
  [[ -f "$f" && -x "$f" ]] || continue
  name=$(basename "$f")
  n=$((n + 1))
  out=$(timeout 60 "$f" --help 2>&1)
  rc=$?
  if ((rc != 0)); then echo "FAIL $name --help: exit code $rc"; fail=1; fi
  if ! grep -qi 'exit codes' <<<"$out"; then echo "FAIL $name --help: no 'Exit codes' in its help"; fail=1; fi
  if head -1 "$f" | grep -q python; then
    timeout 60 "$f" --no-such-option-xyz >/dev/null 2>&1
    rc=$?
    if ((rc != 2)); then echo "FAIL $name --no-such-option-xyz: exit code $rc, not 2"; fail=1; fi
  fi
  if [[ "$name" != biped ]] && ! grep -qx -- "$name" <<<"$biped_help"; then
    echo "FAIL $name: tools/biped has no command for it"
    fail=1
  fi
done
((n >= 30)) || { echo "FAIL only $n executables found in $root/tools"; fail=1; }
((fail == 0)) && echo "tools_help: $n executables in tools/: --help exits 0 and lists the exit codes; biped reaches each"
exit $fail
