#include "supervisor/actuator_fit.h"

#include <cmath>

#include "model/actuators.h"

namespace biped {

namespace {
// The ridge: coefficients this large (the nominal friction, i.e. a 100% error) cost as much as a
// tenth of the window's regressor energy per term. It keeps the solve conditioned when a joint
// barely moves and the fit physical; a 30% error costs a tenth of that.
constexpr double kRidgeFraction = 1e-3;
}  // namespace

void ActuatorFit::reset(int count) {
  count_ = count;
  for (int i = 0; i < count_; ++i) g_[i].setZero();
  A_.setZero();
  filtered_.setZero();
  settled_ = have_data_ = solved_ = false;
}

void ActuatorFit::update(const Eigen::Matrix<double, 7, kNumActuated>& response, const Vec7<double>& qd,
                         const Vec6<double>& u_joint, double decay, double gain, const LowPass2Coefficients* filter,
                         bool in_window, double dt) {
  ActuatorRegressor phi;
  const Vec6<double> motor = u_joint + nominalJointFriction(qd);
  for (int c = 0; c < kNumActuated; ++c) {
    const ActuatorParameters& a = actuatorOf(c);
    // Per joint, in units of the nominal coefficients: 1 is a friction error equal to nominal, a
    // torque constant off by 100%.
    phi.col(3 * c) = response.col(c) * (a.coulomb_Nm * std::tanh(qd[c] / params::kFrictionSmoothing_radps));
    phi.col(3 * c + 1) = response.col(c) * (a.viscous_Nms * qd[c]);
    phi.col(3 * c + 2) = response.col(c) * motor[c];
  }
  if (filter) {
    if (!settled_) low_pass_.settle(phi);
    phi = low_pass_.step(*filter, phi);
  }
  settled_ = true;
  filtered_ = decay * filtered_ + gain * phi;
  if (in_window) {
    A_.noalias() += filtered_.transpose() * filtered_ * dt;
    have_data_ = true;
  }
}

void ActuatorFit::finish() {
  if (!have_data_ || solved_) return;
  ActuatorMat regularized = A_;
  const double ridge = kRidgeFraction * A_.trace() / kActuatorTerms;
  regularized.diagonal().array() += ridge > 0.0 ? ridge : 1e-30;
  const Eigen::LLT<ActuatorMat> llt(regularized);
  inverse_ = llt.solve(ActuatorMat::Identity());
  solved_ = true;
}

double ActuatorFit::corrected(int i, double monitoring) const {
  return solved_ ? monitoring - g_[i].dot(inverse_ * g_[i]) : monitoring;
}

ActuatorVec ActuatorFit::coefficients(int i) const {
  return solved_ ? ActuatorVec(inverse_ * g_[i]) : ActuatorVec::Zero();
}

}  // namespace biped
