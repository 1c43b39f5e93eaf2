// Designs one gait with Ceres: energy-optimal Bezier virtual constraints on the hybrid zero
// dynamics, inequality constraints by an augmented Lagrangian (PHR) around Levenberg-Marquardt
// with bounds. See docs/gait-design.md for the method and tolerances.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "hzd/design_settings.h"
#include "hzd/gait_constraints.h"

namespace biped::hzd {

struct DesignResult {
  std::vector<double> x;
  OrbitEvaluation<double> orbit;
  ConstraintValues<double> constraints;
  double max_violation = 0.0;  // largest scaled g > 0, zero when feasible
  bool feasible = false;
  int outer_iterations = 0;
  int ceres_iterations = 0;
  double seconds = 0.0;
};

// A generic starting point: a 0.2 rad stance angle at touchdown, bent swing knee mid-step,
// arm held forward. Good enough to start the 0 g design; the others warm-start.
std::vector<double> defaultInitialGuess(int degree);

// Re-expresses a design of another degree (degree elevation/reduction by sampling) as a guess.
std::vector<double> convertDegree(const std::vector<double>& x, int from_degree, int to_degree);

DesignResult designGait(const DesignSettings& settings, const std::vector<double>& x0, std::ostream* progress);

// Evaluation and constraints of a given design (no optimization).
DesignResult evaluateDesign(const DesignSettings& settings, const std::vector<double>& x);

}  // namespace biped::hzd
