// The full-order closed loop of a designed gait on the reference plant: its periodic orbit
// (fixed point of the Poincare map on post-impact states, found by iterating the map) and the
// eigenvalues of the map's Jacobian there (central finite differences).
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "control/gait.h"
#include "hzd/gait_evaluation.h"
#include "reference/reference_plant.h"

namespace biped::hzd {

using PostImpactState = Eigen::Matrix<double, 2 * kNumCoords, 1>;

struct FeedbackGains {
  double kp = 400.0;  // 1 / eps^2 with eps = 0.05 s
  double kd = 40.0;   // 2 / eps
};

// Packs a designed orbit into the firmware's gait record.
GaitParameters makeGaitParameters(const OrbitEvaluation<double>& orbit, double payload_kg, FeedbackGains gains);

// One step of the closed loop from a post-impact state; false (with a reason) if the plant failed.
bool poincareMap(const GaitParameters& gait, const PostImpactState& x, double payload_kg, double plant_dt,
                 PostImpactState& next, plant::StepRecord* record, std::string* failure);

struct ClosedLoopCheck {
  bool ok = false;
  std::string failure;
  PostImpactState fixed_point = PostImpactState::Zero();
  double fixed_point_residual = 0.0;  // |P(x*) - x*|
  int iterations = 0;
  std::vector<std::complex<double>> eigenvalues;  // sorted by magnitude, largest first
  double spectral_radius = 0.0;
  plant::StepRecord step;  // the step on the fixed point
};

ClosedLoopCheck checkClosedLoop(const GaitParameters& gait, const PostImpactState& start, double payload_kg,
                                double plant_dt = 1e-4);

}  // namespace biped::hzd
