// The mean signed payload-estimate error of a walk from step 6 (the steps with an estimate), for
// the commissioning tests; 1 kg when no step had one (far outside every tolerance).
#pragma once

#include "walk/walk_session.h"

namespace biped::test {

inline double meanEstimateError(const walk::WalkResult& r, double kg) {
  double sum = 0.0;
  int n = 0;
  for (const walk::StepReport& step : r.steps)
    if (step.k >= 6 && step.p_hat_kg >= 0.0) {
      sum += step.p_hat_kg - kg;
      ++n;
    }
  return n > 0 ? sum / n : 1.0;
}

}  // namespace biped::test
