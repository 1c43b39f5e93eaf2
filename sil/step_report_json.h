// The one writer of the per-step JSON records (`walk --json`, `campaign`, `sil-plant --json`):
// the same field names wherever a step is reported.
#pragma once

#include <ostream>
#include <vector>

#include "step_report.h"

namespace biped::sim {

// One record, {"k": ..., ...} on one line; the supervisor's fields only when p_hat_kg >= 0.
void writeStepJson(std::ostream& out, const StepReport& s);

// `  "steps": [` then one record per line, indented, then `  ]` (no trailing newline).
void writeStepsJson(std::ostream& out, const std::vector<StepReport>& steps);

}  // namespace biped::sim
