// The design constraints as scaled values g <= 0 (feasible), in a fixed order, with a kind for
// reporting the margin left on each. Templated to be differentiated by Ceres.
#pragma once

#include <vector>

#include "hzd/gait_evaluation.h"

namespace biped::hzd {

enum class ConstraintKind : int {
  kNormalForce,
  kFrictionRatio,
  kTorqueLimit,
  kSwingClearance,
  kKneeRange,
  kHipRange,
  kShoulderRange,
  kElbowRange,
  kHandAheadOfHip,
  kThetaRate,
  kSpeedBand,
  kMultiplier,
  kImpactImpulse,
  kLiftOff,
  kTouchdownVelocity,
  kReach,
  kCount,
};

inline const char* constraintName(ConstraintKind k) {
  static const char* names[] = {
      "normal_force",      "friction_ratio",     "torque_limit",       "swing_clearance",
      "knee_range",        "hip_range",          "shoulder_range",     "elbow_range",
      "hand_ahead_of_hip", "theta_rate",         "speed_band",         "restricted_multiplier",
      "impact_impulse",    "old_stance_liftoff", "touchdown_velocity", "swing_leg_reach"};
  return names[static_cast<int>(k)];
}

template <typename S>
struct ConstraintValues {
  std::vector<S> g;
  std::vector<ConstraintKind> kind;
  void add(ConstraintKind k, const S& value) {
    g.push_back(value);
    kind.push_back(k);
  }
};

template <typename S>
ConstraintValues<S> evaluateConstraints(const OrbitEvaluation<S>& ev, const DesignSettings& cfg) {
  ConstraintValues<S> c;
  const S force_scale(100.0);
  const Vec6<double> limits = torqueLimits();
  const int n = static_cast<int>(ev.samples.size());
  for (int j = 0; j < n; ++j) {
    const OrbitSample<S>& smp = ev.samples[j];
    const S fx = smp.ground_reaction[0], fz = smp.ground_reaction[1];
    c.add(ConstraintKind::kNormalForce, (S(cfg.min_normal_force_N) - fz) / force_scale);
    c.add(ConstraintKind::kFrictionRatio, (fx - S(cfg.max_friction_ratio) * fz) / force_scale);
    c.add(ConstraintKind::kFrictionRatio, (-fx - S(cfg.max_friction_ratio) * fz) / force_scale);
    for (int i = 0; i < kNumActuated; ++i) {
      c.add(ConstraintKind::kTorqueLimit, (smp.u[i] - S(limits[i])) / S(limits[i]));
      c.add(ConstraintKind::kTorqueLimit, (-smp.u[i] - S(limits[i])) / S(limits[i]));
    }
    if (j > 0 && j < n - 1) {
      const S profile = S(4.0) * smp.s * (S(1.0) - smp.s);
      c.add(ConstraintKind::kSwingClearance,
            (S(cfg.swing_clearance_m) * profile - smp.swing_toe[1]) / S(cfg.swing_clearance_m));
    }
    for (int knee : {kStanceKnee, kSwingKnee}) {
      c.add(ConstraintKind::kKneeRange, (S(params::kKneeMin_rad) - smp.q[knee]) / S(0.1));
      c.add(ConstraintKind::kKneeRange, (smp.q[knee] - S(params::kKneeMax_rad)) / S(0.1));
    }
    for (int hip : {kStanceHip, kSwingHip}) {
      c.add(ConstraintKind::kHipRange, (S(params::kHipMin_rad) - smp.q[hip]) / S(0.1));
      c.add(ConstraintKind::kHipRange, (smp.q[hip] - S(params::kHipMax_rad)) / S(0.1));
    }
    c.add(ConstraintKind::kShoulderRange, (S(params::kShoulderMin_rad) - smp.q[kShoulder]) / S(0.1));
    c.add(ConstraintKind::kShoulderRange, (smp.q[kShoulder] - S(params::kShoulderMax_rad)) / S(0.1));
    c.add(ConstraintKind::kElbowRange, (S(params::kElbowMin_rad) - smp.q[kElbow]) / S(0.1));
    c.add(ConstraintKind::kElbowRange, (smp.q[kElbow] - S(params::kElbowMax_rad)) / S(0.1));
    c.add(ConstraintKind::kHandAheadOfHip, (S(params::kHandAheadOfHipMin_m) - smp.hand_ahead_of_hip) / S(0.05));
    c.add(ConstraintKind::kThetaRate, (S(cfg.min_theta_rate) - smp.dtheta) / S(0.2));
    // A sign change of I or a negative zeta would make the rate meaningless: keep both positive.
    c.add(ConstraintKind::kThetaRate, (S(1e-3) - smp.inertia) / S(1.0));
    c.add(ConstraintKind::kThetaRate, (S(1e-4) - smp.zeta) / S(1.0));
  }
  c.add(ConstraintKind::kSpeedBand, (S(cfg.min_speed_mps) - ev.speed) / S(0.1));
  c.add(ConstraintKind::kSpeedBand, (ev.speed - S(cfg.max_speed_mps)) / S(0.1));
  c.add(ConstraintKind::kMultiplier, (ev.multiplier - S(cfg.max_restricted_multiplier)) / S(0.1));
  c.add(ConstraintKind::kMultiplier, (S(0.0) - ev.multiplier) / S(0.1));
  // The impulse and the old stance toe's velocity are linear in the pre-impact theta rate.
  const ImpactResult<S>& im = ev.shape.impact;
  const S rate = ev.theta_rate_minus;
  const S impulse_x = im.impulse[0] * rate, impulse_z = im.impulse[1] * rate;
  c.add(ConstraintKind::kImpactImpulse, (S(1.0) - impulse_z) / S(10.0));
  c.add(ConstraintKind::kImpactImpulse, (impulse_x - S(cfg.max_friction_ratio) * impulse_z) / S(10.0));
  c.add(ConstraintKind::kImpactImpulse, (-impulse_x - S(cfg.max_friction_ratio) * impulse_z) / S(10.0));
  c.add(ConstraintKind::kLiftOff, (S(cfg.min_liftoff_speed_mps) - im.old_stance_toe_velocity[1] * rate) / S(0.1));
  const OrbitSample<S>& last = ev.samples[n - 1];
  c.add(ConstraintKind::kTouchdownVelocity, (last.swing_toe_velocity[1] + S(cfg.min_touchdown_speed_mps)) / S(0.1));
  c.add(ConstraintKind::kReach, (ev.shape.hip_height_ratio - S(0.999)) / S(0.01));
  return c;
}

}  // namespace biped::hzd
