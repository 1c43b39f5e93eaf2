// The actuators of the canonical model, in model coordinates (stance hip, stance knee, swing hip,
// swing knee, shoulder, elbow): the reflected rotor inertia that M carries on the actuated
// coordinates, and the nominal joint friction the control law compensates.
//
// The motor torque u drives the joint against friction: the joint torque entering the rigid-body
// dynamics is u - f(qd), f(qd) = coulomb tanh(qd / eps) + viscous qd (kFrictionSmoothing_radps).
// Friction is not in h, so h stays the conservative bias (C qd + G) the energy checks rely on.
#pragma once

#include <cmath>

#include "model/coordinates.h"
#include "model/robot_parameters.h"

namespace biped {

// The actuator of an actuated model coordinate (legs are alike, so stance/swing roles do not
// matter). Physical joints (io/sensed_state.h) 4 and 5 are the shoulder and elbow too, so a
// physical joint index gives its actuator as well.
constexpr const ActuatorParameters& actuatorOf(int coord) {
  return coord == kShoulder || coord == kElbow ? params::kArmActuator : params::kLegActuator;
}

inline Vec6<double> reflectedRotorInertia() {
  Vec6<double> j;
  for (int c = 0; c < kNumActuated; ++c) j[c] = actuatorOf(c).reflectedInertia();
  return j;
}

inline Vec6<double> torqueLimits() {
  Vec6<double> l;
  for (int c = 0; c < kNumActuated; ++c) l[c] = actuatorOf(c).torque_limit_Nm;
  return l;
}

// Friction torque of one joint, scaled (1 = nominal; plants use the true scale).
template <typename S>
S jointFriction(const ActuatorParameters& a, const S& rate, double scale = 1.0) {
  using std::tanh;
  return S(scale) * (S(a.coulomb_Nm) * tanh(rate / S(params::kFrictionSmoothing_radps)) + S(a.viscous_Nms) * rate);
}

// Nominal friction of the six actuated coordinates at rates qd (the first six of a Vec7 work too).
template <typename Derived>
Vec6<typename Derived::Scalar> nominalJointFriction(const Eigen::MatrixBase<Derived>& qd) {
  using S = typename Derived::Scalar;
  Vec6<S> f;
  for (int c = 0; c < kNumActuated; ++c) f[c] = jointFriction<S>(actuatorOf(c), qd[c]);
  return f;
}

}  // namespace biped
