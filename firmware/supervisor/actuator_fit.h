// Unknown actuator errors (joint friction and torque constants), fitted per candidate over the
// monitoring window (docs/supervisor.md). A joint torque error dt on the actuated joints moves the
// accelerations by M^-1 B dt: affine in the coefficients, like the payload. With
// dt = sum_k c_k phi_k (per joint a Coulomb term, a viscous term and the motor torque, for a
// torque-constant error), each estimator's error e_p, filtered like it (e' = -lambda e + r), becomes
// e_p - Phi c, and the best c for candidate p leaves the monitoring signal
//   l_p* = l_p - g_p^T (A + R)^-1 g_p,   A = int Phi^T Phi dt,   g_p = int Phi^T e_p dt,
// R a small ridge on the coefficients' physical range. Phi is computed with the payload-free M
// (the bank's factorization, shared by every candidate). Static memory.
#pragma once

#include <Eigen/Core>
#include <array>

#include "common/second_order_lowpass.h"
#include "model/dynamics.h"
#include "supervisor/candidates.h"

namespace biped {

inline constexpr int kActuatorTerms = 18;  // Coulomb, viscous and torque constant, six joints
using ActuatorVec = Eigen::Matrix<double, kActuatorTerms, 1>;
using ActuatorMat = Eigen::Matrix<double, kActuatorTerms, kActuatorTerms>;
using ActuatorRegressor = Eigen::Matrix<double, 7, kActuatorTerms>;

class ActuatorFit {
 public:
  // A new window: no data, every candidate's correlation zero.
  void reset(int count);
  // One tick, before the candidates accumulate: the regressors at this state, through the same
  // low-pass (if any) and the same error filter (decay, gain) as the estimators' errors.
  // response: M0^-1 B (the payload-free mass matrix's answer to a unit torque on each actuated
  // joint, from the bank's own factorization); u_joint: the joint torque applied during the tick
  // that ended (motor torque less nominal friction).
  void update(const Eigen::Matrix<double, 7, kNumActuated>& response, const Vec7<double>& qd, const Vec6<double>& u_joint, double decay, double gain,
              const LowPass2Coefficients* filter, bool in_window, double dt);
  // Candidate i's filtered error this tick (in the window only).
  void accumulate(int i, const Vec7<double>& error, double dt) { g_[i].noalias() += filtered_.transpose() * error * dt; }
  // Zeroes the filtered regressors with the estimators' errors (the window's start).
  void clearFiltered() { filtered_.setZero(); }
  // The window's end: solves for the correction (once).
  void finish();
  // The monitoring signal of candidate i with its best friction correction, and the correction
  // (in units of the nominal coefficients); after finish(), else unchanged and zero.
  double corrected(int i, double monitoring) const;
  ActuatorVec coefficients(int i) const;

 private:
  int count_ = 0;
  bool settled_ = false, have_data_ = false, solved_ = false;
  ActuatorRegressor filtered_ = ActuatorRegressor::Zero();
  LowPass2State<ActuatorRegressor> low_pass_{};
  ActuatorMat A_ = ActuatorMat::Zero();
  ActuatorMat inverse_ = ActuatorMat::Zero();
  std::array<ActuatorVec, kMaxCandidates> g_{};
};

}  // namespace biped
