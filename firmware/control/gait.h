// One gait of the library: the virtual constraints (Bezier in the normalized phase) and the
// feedback gains of its controller. Plain data, so the gain library compiles in as constants.
#pragma once

#include "control/bezier.h"
#include "model/coordinates.h"

namespace biped {

struct GaitParameters {
  double nominal_payload_kg;
  int degree;                                        // Bezier degree M
  double alpha[kNumActuated][kMaxBezierDegree + 1];  // hd_i(s) = sum_k alpha[i][k] B_k,M(s)
  double theta_plus;                                 // phase at the start of a step (rad)
  double theta_minus;                                // phase at touchdown (rad)
  double kp;                                         // output PD: v = -kp y - kd ydot
  double kd;
  double step_duration_s;              // nominal, on the periodic orbit
  double fixed_point[2 * kNumCoords];  // post-impact (q, qd) on the periodic orbit
};

template <typename S>
S normalizedPhase(const GaitParameters& g, const S& theta) {
  return (theta - g.theta_plus) / (g.theta_minus - g.theta_plus);
}

// hd(theta) and its first two derivatives in theta (not s).
struct DesiredOutputs {
  Vec6<double> hd, dhd, ddhd;
};

inline DesiredOutputs desiredOutputs(const GaitParameters& g, double theta) {
  const double inv_span = 1.0 / (g.theta_minus - g.theta_plus);
  const double s = normalizedPhase(g, theta);
  DesiredOutputs d;
  for (int i = 0; i < kNumActuated; ++i) {
    const BezierValue<double> b = bezier<double>(g.alpha[i], g.degree, s);
    d.hd[i] = b.value;
    d.dhd[i] = b.d1 * inv_span;
    d.ddhd[i] = b.d2 * inv_span * inv_span;
  }
  return d;
}

}  // namespace biped
