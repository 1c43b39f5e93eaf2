// The gait of controller r at a speed between two designed ones (gains/speed/speed_library.h):
// every field blended linearly in speed between the two neighbouring rows, as HZD gait libraries
// over speed do. The blend keeps what is linear exactly: the Bezier ends alpha_0 and alpha_M are
// related by the relabelling, a linear map, so position continuity across the impact survives
// the blend; alpha_1 (the post-impact velocity, a nonlinear map of the pre-impact state) is only
// near it, and the closed-loop check (tools/speed-check) measures what that costs.
#pragma once

#include "control/gait.h"

namespace biped {

struct SpeedLibrary {
  const GaitParameters* const* rows;  // rows[k][r]: controller r at speeds[k]
  const double* speeds;               // ascending, m/s
  int speed_count;
  int gait_count;
  double minSpeed() const { return speeds[0]; }  // the range a speed command must lie in
  double maxSpeed() const { return speeds[speed_count - 1]; }
};

// Where a speed falls: rows lower and lower + 1 (equal at the ends), weight of the upper one.
struct SpeedBracket {
  int lower = 0;
  int upper = 0;
  double weight = 0.0;
};

// Speeds outside the designed range clamp to its ends (the caller validates commands first).
inline SpeedBracket bracketSpeed(const SpeedLibrary& lib, double speed) {
  SpeedBracket b;
  const int last = lib.speed_count - 1;
  if (!(speed > lib.speeds[0])) return b;  // also NaN: the slowest row, never an invalid blend
  if (speed >= lib.speeds[last]) {
    b.lower = b.upper = last;
    return b;
  }
  while (b.lower + 1 < last && lib.speeds[b.lower + 1] <= speed) ++b.lower;
  b.upper = b.lower + 1;
  b.weight = (speed - lib.speeds[b.lower]) / (lib.speeds[b.upper] - lib.speeds[b.lower]);
  return b;
}

// The designed speed nearest a speed (its row): a walk starts on that row's orbit, since a
// blended fixed point is not exactly on the ground (the kinematics are not linear).
inline int nearestSpeedRow(const SpeedLibrary& lib, double speed) {
  const SpeedBracket b = bracketSpeed(lib, speed);
  return b.weight > 0.5 ? b.upper : b.lower;
}

inline double blend(double a, double b, double w) { return a + w * (b - a); }

// Controller r of the library at this speed, written into out (no allocation: a tick may call it).
inline void interpolateGait(const SpeedLibrary& lib, double speed, int r, GaitParameters& out) {
  const SpeedBracket b = bracketSpeed(lib, speed);
  const GaitParameters& lo = lib.rows[b.lower][r];
  const GaitParameters& hi = lib.rows[b.upper][r];
  const double w = b.weight;
  out = lo;
  for (int i = 0; i < kNumActuated; ++i)
    for (int k = 0; k <= kMaxBezierDegree; ++k) out.alpha[i][k] = blend(lo.alpha[i][k], hi.alpha[i][k], w);
  out.theta_plus = blend(lo.theta_plus, hi.theta_plus, w);
  out.theta_minus = blend(lo.theta_minus, hi.theta_minus, w);
  out.kp = blend(lo.kp, hi.kp, w);
  out.kd = blend(lo.kd, hi.kd, w);
  out.step_duration_s = blend(lo.step_duration_s, hi.step_duration_s, w);
  for (int i = 0; i < 2 * kNumCoords; ++i) out.fixed_point[i] = blend(lo.fixed_point[i], hi.fixed_point[i], w);
}

}  // namespace biped
