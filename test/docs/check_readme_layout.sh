#!/usr/bin/env bash
# The house's map against the house: the README's layout table and the rooms block of
# docs/architecture.md (between <!-- rooms:begin --> and <!-- rooms:end -->) against the tree.
#   1. every folder the README's layout table names exists;
#   2. every folder one level under firmware/, sil/ and tools/ that holds source files (ignoring
#      __pycache__) is named in the README's layout table and in the rooms block;
#   3. every room of the rooms block exists, one line per room: "- `path/` — what it holds";
#   4. the firmware rooms of the rooms block are, in order, the order=(...) array of
#      test/layering/check_layering.sh (the floors each include only those before them).
# Usage: check_readme_layout.sh SOURCE_DIR. Exit 0 when all hold, 1 otherwise (each failure named).
set -euo pipefail
root=${1:?usage: check_readme_layout.sh SOURCE_DIR}
readme=$root/README.md
arch=$root/docs/architecture.md
layering=$root/test/layering/check_layering.sh
status=0
fail() { echo "check_readme_layout: $*" >&2; status=1; }

for f in "$readme" "$arch" "$layering"; do
  [[ -f $f ]] || { echo "check_readme_layout: missing $f" >&2; exit 1; }
done

# The README's layout table: rows of the "## Layout" section whose first cell names folders in
# backticks ("| `firmware/common/` |", or several: "| `bench/`, `fuzz/` |").
mapfile -t table < <(awk '
  /^## / { inside = ($0 ~ /^## Layout/) ; next }
  inside && /^\| *`/ {
    split($0, cells, "|"); cell = cells[2]
    while (match(cell, /`[^`]+\/`/)) { print substr(cell, RSTART + 1, RLENGTH - 2); cell = substr(cell, RSTART + RLENGTH) }
  }' "$readme")
[[ ${#table[@]} -gt 0 ]] || fail "README.md has no layout table (rows like '| \`firmware/common/\` |' under '## Layout')"

# The rooms block of docs/architecture.md.
if ! grep -q '^<!-- rooms:begin -->' "$arch" || ! grep -q '^<!-- rooms:end -->' "$arch"; then
  fail "docs/architecture.md has no <!-- rooms:begin --> / <!-- rooms:end --> block"
fi
mapfile -t block < <(awk '/^<!-- rooms:end -->/ { inside = 0 } inside && NF { print } /^<!-- rooms:begin -->/ { inside = 1 }' "$arch")
rooms=()
room_re='^- `([^`]+/)` — .+'
for line in "${block[@]}"; do
  if [[ $line =~ $room_re ]]; then
    rooms+=("${BASH_REMATCH[1]}")
  else
    fail "docs/architecture.md rooms block: not '- \`path/\` — what it holds': $line"
  fi
done
[[ ${#rooms[@]} -gt 0 ]] || fail "docs/architecture.md's rooms block lists no room"

contains() {  # contains NEEDLE ITEMS...
  local needle=$1; shift
  local item
  for item in "$@"; do [[ $item == "$needle" ]] && return 0; done
  return 1
}

# 1 and 3: what the map names exists.
for d in "${table[@]}"; do
  [[ -d $root/$d ]] || fail "README.md's layout table names $d, which does not exist"
done
for d in "${rooms[@]}"; do
  [[ -d $root/$d ]] || fail "docs/architecture.md's rooms block names $d, which does not exist"
done

# 2: what the tree holds is on the map.
checked=0
for top in firmware sil tools; do
  [[ -d $root/$top ]] || { fail "$top/ does not exist"; continue; }
  for dir in "$root/$top"/*/; do
    [[ -d $dir ]] || continue
    name=$(basename "$dir")
    [[ $name == __pycache__ ]] && continue
    if [[ -n $(find "$dir" -path '*/__pycache__' -prune -o -type f \( -name '*.h' -o -name '*.hpp' -o -name '*.cpp' \
               -o -name '*.cc' -o -name '*.c' -o -name '*.py' -o -name '*.java' \) -print -quit) ]]; then
      room="$top/$name/"
      checked=$((checked + 1))
      contains "$room" "${table[@]}" || fail "$room holds source files but is not in README.md's layout table"
      contains "$room" "${rooms[@]}" || fail "$room holds source files but is not in docs/architecture.md's rooms block"
    fi
  done
done

# 4: the firmware floors in the layering order.
order_line=$(grep -E '^[[:space:]]*order=\(' "$layering" | head -n 1 || true)
if [[ -z $order_line ]]; then
  fail "test/layering/check_layering.sh has no order=(...) array"
else
  read -r -a order <<<"$(sed -E 's/^[[:space:]]*order=\(([^)]*)\).*/\1/' <<<"$order_line")"
  listed=()
  floor_re='^firmware/([^/]+)/$'
  for d in "${rooms[@]}"; do
    if [[ $d =~ $floor_re ]]; then listed+=("${BASH_REMATCH[1]}"); fi
  done
  if [[ "${listed[*]}" != "${order[*]}" ]]; then
    fail "docs/architecture.md lists the firmware rooms as (${listed[*]}), the layering order is (${order[*]})"
  fi
fi

if [[ $status -eq 0 ]]; then
  echo "check_readme_layout: ok: ${#table[@]} folders in README.md's table and ${#rooms[@]} rooms exist; the $checked source folders under firmware/, sil/, tools/ are on both; firmware floors in the layering order (${order[*]})"
fi
exit $status
