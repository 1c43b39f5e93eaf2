#!/usr/bin/env bash
# tools/style-check on files of its own (the tree's style is not this test's business): a
# misformatted C++ file, a misformatted Python file, a Python file with a lint error and an
# extension-less Python script fail with exit code 1 and are named; the same files formatted
# (clang-format / ruff format with the repository's configurations) pass with 0; --python-only and
# --cpp-only skip the other half; a usage error exits 2. Usage: style_check_test.sh ROOT
set -uo pipefail
root=${1:?usage: style_check_test.sh ROOT}
tool="$root/tools/style-check"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0

cat >"$tmp/bad.cpp" <<'CPP'
#include <vector>
int   sum(const std::vector<int>&v){int s=0;for(int x:v){s+=x;}
return s;}
CPP
cat >"$tmp/bad.py" <<'PY'
def f( x ):
    return {'a':x,
        'b' : 2}
PY
cat >"$tmp/lint.py" <<'PY'
import os


def f(x):
    return x
PY
printf '#!/usr/bin/env python3\nprint( "x" )\n' >"$tmp/script"

expect() {  # expect CODE TEXT-IN-OUTPUT -- style-check arguments
  local code=$1 text=$2
  shift 3
  out=$("$tool" "$@" 2>&1)
  rc=$?
  if [[ $rc -ne $code ]] || { [[ -n "$text" ]] && ! grep -qF -- "$text" <<<"$out"; }; then
    echo "FAIL style-check $*: exit $rc (want $code), output:"
    echo "$out" | sed 's/^/  /'
    fail=1
  else
    echo "ok   style-check $* -> $rc"
  fi
}
expect 1 "$tmp/bad.cpp" -- --files "$tmp/bad.cpp"
# The formatted copies, by the tools themselves (the first call installed clang-format if missing).
clang-format --style="file:$root/.clang-format" "$tmp/bad.cpp" >"$tmp/good.cpp"
python3 -m ruff format --config "$root/ruff.toml" --no-cache - <"$tmp/bad.py" >"$tmp/good.py"
printf '#!/usr/bin/env python3\nprint("x")\n' >"$tmp/good_script"
expect 0 "" -- --files "$tmp/good.cpp"
expect 1 "$tmp/bad.py" -- --files "$tmp/bad.py"
expect 0 "" -- --files "$tmp/good.py"
expect 1 "F401" -- --files "$tmp/lint.py"
expect 1 "$tmp/script" -- --files "$tmp/script"
expect 0 "" -- --files "$tmp/good_script"
expect 1 "$tmp/bad.cpp" -- --files "$tmp/good.py" "$tmp/bad.cpp"
expect 0 "" -- --python-only --files "$tmp/bad.cpp" "$tmp/good.py"
expect 0 "" -- --cpp-only --files "$tmp/bad.py" "$tmp/good.cpp"
expect 2 "" -- --no-such-option
expect 2 "" -- --files
expect 2 "" -- --python-only --cpp-only
expect 2 "" -- --files "$tmp/missing.cpp"
((fail == 0)) && echo "style_check_test: misformatted C++ and Python fail (1) and are listed, formatted ones pass (0)"
exit $fail
