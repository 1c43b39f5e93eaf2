#!/usr/bin/env bash
# The dependency rules of docs/architecture: firmware/ includes nothing from the plants, the
# design tools, ODE or Ceres; the supervisor sees no plant (so it cannot read the true payload);
# every folder of firmware/ only looks down.
set -euo pipefail
root=${1:?usage: check_layering.sh SOURCE_DIR}
status=0
if grep -rnE '#include\s*[<"](ceres/|ode/|plant/|sil/|hzd/|walk/|common/json|nlohmann/)' "$root/firmware"; then
  echo "layering: firmware/ must not include plants, design tools, ODE, Ceres or a JSON library" >&2
  status=1
fi
if grep -rnE 'payload_schedule|PayloadSchedule|ReferencePlant|dWorld|plant_truth|PlantTruth' "$root/firmware"; then
  echo "layering: firmware/ refers to plant-side payload or truth" >&2
  status=1
fi
# Each folder of firmware/ looks only down this order (a folder may include itself and those
# before it): the walking tick composes estimation, the supervisor and the control law.
order=(common model io control estimation supervisor walking app)
for ((i = 0; i < ${#order[@]}; ++i)); do
  dir=${order[i]}
  [[ -d "$root/firmware/$dir" ]] || continue
  allowed=$(IFS='|'; echo "${order[*]:0:i+1}")
  [[ $dir == app ]] && allowed+="|biped_lcm"  # the generated message types: only the process talks LCM
  if grep -rnE '#include\s*"[a-z_]+/' "$root/firmware/$dir" | grep -vE "#include\s*\"($allowed)/"; then
    echo "layering: firmware/$dir includes a folder above it (order: ${order[*]})" >&2
    status=1
  fi
done
[[ $status -eq 0 ]] && echo "layering: firmware depends only on the model, its own code, Eigen and the generated gains; every folder looks down (${order[*]})"
exit $status
