#include "control/hzd_control_law.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "control/phase.h"
#include "model/dynamics.h"

namespace biped {

ControlOutput hzdControl(const GaitParameters& gait, const Vec7<double>& q, const Vec7<double>& qd) {
  return hzdControl(gait, q, qd, computeDynamicsTerms<double>(q, qd));
}

ControlOutput hzdControl(const GaitParameters& gait, const Vec7<double>& q, const Vec7<double>& qd,
                         const DynamicsTerms<double>& terms, const Vec6<double>* motor_rate,
                         double derivative_bound_fraction) {
  ControlOutput out{};
  const double theta = stanceLegAngle<double>(q);
  const double dtheta = stanceLegAngle<double>(qd);
  out.s = normalizedPhase(gait, theta);
  const DesiredOutputs d = desiredOutputs(gait, theta);

  // dy/dq = [I 0] - dhd c^T
  Eigen::Matrix<double, kNumActuated, kNumCoords> Jy = Eigen::Matrix<double, kNumActuated, kNumCoords>::Zero();
  Jy.leftCols<kNumActuated>().setIdentity();
  for (int j = 0; j < kNumCoords; ++j) Jy.col(j) -= d.dhd * kThetaCoefficients[j];

  out.y = q.head<kNumActuated>() - d.hd;
  out.dy = Jy * qd;

  const double p = gait.nominal_payload_kg;
  const Eigen::LLT<Mat7<double>> llt(terms.M(p));
  Eigen::Matrix<double, kNumCoords, kNumActuated + 1> rhs;
  rhs.leftCols<kNumActuated>() = inputMatrix();
  rhs.col(kNumActuated) = -terms.h(p);
  const Eigen::Matrix<double, kNumCoords, kNumActuated + 1> sol = llt.solve(rhs);
  const Eigen::Matrix<double, 6, 6> decoupling = Jy * sol.leftCols<kNumActuated>();
  const Vec6<double> lf2 = Jy * sol.col(kNumActuated) - d.ddhd * dtheta * dtheta;
  Vec6<double> v = -gait.kp * out.y - gait.kd * out.dy;
  // The derivative term on the motors' rates when they are measured (collocated damping, above).
  if (motor_rate) v -= gait.kd * (*motor_rate - qd.head<kNumActuated>());

  const Eigen::PartialPivLU<Eigen::Matrix<double, 6, 6>> lu(decoupling);
  out.valid = llt.info() == Eigen::Success && std::abs(lu.determinant()) > 1e-12;
  out.friction = nominalJointFriction(qd);
  const Vec6<double> limit = torqueLimits();
  out.damping_bounded = false;
  if (!out.valid) {
    out.u_unsaturated = Vec6<double>::Zero();
  } else if (motor_rate && derivative_bound_fraction > 0.0) {
    // The derivative term's torque apart, bounded per joint (bounded collocated damping, above).
    const Vec6<double> dy_motor = out.dy + (*motor_rate - qd.head<kNumActuated>());
    const Vec6<double> damping = lu.solve(-gait.kd * dy_motor);
    const Vec6<double> bound = derivative_bound_fraction * limit;
    const Vec6<double> bounded = damping.cwiseMax(-bound).cwiseMin(bound);
    out.damping_bounded = (bounded != damping);
    out.u_unsaturated = lu.solve(-gait.kp * out.y - lf2) + bounded + out.friction;
  } else {
    out.u_unsaturated = lu.solve(v - lf2) + out.friction;
  }
  out.u = out.u_unsaturated.cwiseMax(-limit).cwiseMin(limit);
  out.saturated = (out.u != out.u_unsaturated);
  return out;
}

}  // namespace biped
