#!/usr/bin/env bash
# The dependency rules of docs/architecture: firmware/ includes nothing from the plants, the
# design tools, ODE or Ceres; the supervisor sees no plant (so it cannot read the true payload).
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
if grep -rnE '#include' "$root/firmware/supervisor" | grep -vE '"(model|control|supervisor)/|<(array|cmath|cstdint|cstring|algorithm)>'; then
  echo "layering: the supervisor includes something outside model/, control/ and the standard library" >&2
  status=1
fi
[[ $status -eq 0 ]] && echo "layering: firmware depends only on the model, its own code, Eigen and the generated gains"
exit $status
