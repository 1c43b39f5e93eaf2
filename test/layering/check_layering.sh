#!/usr/bin/env bash
# The dependency rules of docs/architecture.md: the firmware's floors each look only down; the
# firmware includes nothing from the plants, the design tools, ODE or Ceres; the SIL includes no
# tool; the design tools see the exact model, never the sensor models or ODE.
# Usage: check_layering.sh SOURCE_DIR. Exit codes: 0 every rule holds, 1 a rule is broken, 2 usage.
set -euo pipefail
root=${1:?usage: check_layering.sh SOURCE_DIR}
[[ -d "$root/firmware" ]] || { echo "check_layering.sh: $root/firmware not found" >&2; exit 2; }
status=0
broken() { echo "layering: $*" >&2; status=1; }

# sensors/ here is sil/sensors (the sensor models); the firmware's own types are in sensing/.
if grep -rnE '#include\s*[<"](ceres/|ode/|reference/|sensors/|sil/|hzd/|walk/|commissioning/|log/|common/json_read|nlohmann/)' "$root/firmware"; then
  broken "firmware/ must not include plants, sensor models, design tools, ODE, Ceres or a JSON library"
fi
if grep -rnE 'payload_schedule|PayloadSchedule|ReferencePlant|dWorld|plant_truth|PlantTruth' "$root/firmware"; then
  broken "firmware/ refers to plant-side payload or truth"
fi
if grep -rnE '#include\s*"(hzd|walk|commissioning|log|urdf|operator)/' "$root/sil"; then
  broken "sil/ must not include the tools"
fi
if grep -rnE '#include\s*"(sensors|ode)/|robot_profile\.h' "$root/tools/hzd"; then
  broken "the design tools (tools/hzd) must see the exact model only, not sensor models or ODE"
fi

# The firmware's floors, bottom up: a floor may include itself and those below it. The data flow
# runs sensing -> estimation -> control and supervisor -> walking -> commander -> transport; the
# platform (real-time primitives) sits under everything that is not general.
order=(common platform model sensing estimation control supervisor walking commander transport app)
for dir in "$root"/firmware/*/; do
  name=$(basename "$dir")
  [[ " ${order[*]} " == *" $name "* ]] || broken "firmware/$name is not a floor of the order (${order[*]})"
done
for ((i = 0; i < ${#order[@]}; ++i)); do
  dir=${order[i]}
  [[ -d "$root/firmware/$dir" ]] || continue
  allowed=$(IFS='|'; echo "${order[*]:0:i+1}")
  # The generated message types: only the floors that talk LCM.
  [[ $dir == transport || $dir == app ]] && allowed+="|biped_lcm"
  # The generated gain tables of the speed library (gains/speed/): the process chooses them.
  [[ $dir == app ]] && allowed+="|speed"
  if grep -rnE '#include\s*"[a-z_]+/' "$root/firmware/$dir" | grep -vE "#include\s*\"($allowed)/"; then
    broken "firmware/$dir includes a floor above it (order: ${order[*]})"
  fi
done
[[ $status -eq 0 ]] && echo "layering: every firmware floor looks down (${order[*]}); firmware sees no plant, tool, ODE or Ceres; sil sees no tool; the design tools see no sensor model"
exit $status
