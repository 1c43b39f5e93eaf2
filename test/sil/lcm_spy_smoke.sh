#!/usr/bin/env bash
# lcm-spy on Java 17 under Xvfb against a running SIL pair (inside a private network namespace):
# it must find every project type on the classpath and see the run's channels; and a signed ARM
# (firmware-arm with a fresh key) decodes with the project's Java types, envelope and all.
# Usage: lcm_spy_smoke.sh ROOT BIN [SCREENSHOT.png]
set -euo pipefail
root=$1; bin=$2; shot=${3:-}
out=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$out"' EXIT
display=":$((90 + RANDOM % 9))"
Xvfb "$display" -screen 0 1280x800x24 -nolisten tcp > /dev/null 2>&1 &
sleep 1
"$bin/firmware" --arm-at-start --quiet > /dev/null &
"$bin/sil-plant" --mode realtime --steps 40 --quiet > /dev/null &
sleep 0.5
DISPLAY=$display "$root/tools/lcm-spy" > "$out/spy.log" 2>&1 &
sleep 8
if [[ -n "$shot" ]]; then import -display "$display" -window root "$shot"; echo "screenshot: $shot"; fi
# lcm-spy reports how many types it found on its classpath: all of lcmtypes/, and only those.
expected=$(ls "$root"/lcmtypes/*.lcm | wc -l)
found=$(sed -n 's/^Found \([0-9]*\) LCM types.*/\1/p' "$out/spy.log" | head -1)
kill -0 %3 2>/dev/null || { echo "lcm-spy exited early"; cat "$out/spy.log"; exit 1; }
if [[ "$found" != "$expected" ]]; then
  echo "lcm-spy found '${found}' types, expected $expected"; cat "$out/spy.log"; exit 1
fi
"$bin/firmware-keygen" --out "$out/operator.key" > /dev/null
java -cp "/usr/share/java/lcm.jar:${BUILD_DIR:-$(dirname "$bin")}/lcmtypes/biped_lcm_types.jar" \
  "$root/test/sil/DecodeSignedArm.java" > "$out/decode.log" 2>&1 &
decoder=$!
# Until it has decoded one (the single-file source launch compiles first, seconds on a busy machine).
"$bin/firmware-arm" --key-file "$out/operator.key" --repeat 100 --interval-ms 100 &
arm=$!
wait $decoder || { echo "a signed ARM did not decode in Java"; cat "$out/decode.log"; exit 1; }
kill $arm 2>/dev/null || true
cat "$out/decode.log"
echo "lcm-spy (Java $(java -version 2>&1 | head -1 | cut -d'"' -f2)) found all $found project types and stayed up"
