// Single-support dynamics, stance toe pinned: M(q,p) qdd + h(q,qd,p) = B tau, tau the joint
// torques (the motors' torque minus joint friction, model/actuators.h).
// The payload p (kg, a point mass at the hand) enters affinely: M = M0 + p M1, h = h0 + p h1,
// with M1 = Jh^T Jh and h1 = Jh^T (Jh-dot qd) + g Jh_z^T, Jh the hand's linear Jacobian.
// M0 carries the reflected rotor inertia N^2 J on the six actuated (relative) coordinates: a
// rotor spins at N times its joint's relative rate, so it adds 1/2 N^2 J qd_i^2 of kinetic energy
// (the rotor's share of its housing link's rotation is neglected, as is usual for N >> 1).
#pragma once

#include <Eigen/Cholesky>

#include "model/actuators.h"
#include "model/link_space_dynamics.h"

namespace biped {

template <typename S>
struct DynamicsTerms {
  Mat7<S> M0, M1;
  Vec7<S> h0, h1;  // bias h = C qd + G
  Vec7<S> G0, G1;
  Mat27<S> hand_jacobian;

  Mat7<S> M(double p) const { return M0 + p * M1; }
  Vec7<S> h(double p) const { return h0 + p * h1; }
  Vec7<S> G(double p) const { return G0 + p * G1; }
};

// Adds the reflected rotor inertia to the actuated coordinates' diagonal. rotor_scale is 1 for the
// robot; the gait design's continuation (hzd-design --rotor-scale) walks it up from 0.
template <typename Matrix>
void addRotorInertia(Matrix& M, double rotor_scale) {
  using S = typename Matrix::Scalar;
  const Vec6<double> j = reflectedRotorInertia();
  for (int c = 0; c < kNumActuated; ++c) M(c, c) += S(rotor_scale * j[c]);
}

// d: the robot's mass distribution about the stance toe (the nominal table's by default; a
// commissioned robot's from its robot file, model/robot_identity.h).
template <typename S>
DynamicsTerms<S> computeDynamicsTerms(const LinkTrig<S>& t, const MassDistribution& d, double rotor_scale = 1.0) {
  DynamicsTerms<S> out;
  out.M0 = distributionMassMatrix<S>(d.K, d.link_inertia, t);
  addRotorInertia(out.M0, rotor_scale);
  out.G0 = distributionGravity<S>(d.first_moment, t);
  out.h0 = distributionVelocityProduct<S>(d.K, t) + out.G0;
  out.hand_jacobian = pointJacobian<S>(pinned::kHand, t);
  out.M1 = out.hand_jacobian.transpose() * out.hand_jacobian;
  out.G1 = params::kGravity * out.hand_jacobian.row(1).transpose();
  out.h1 = out.hand_jacobian.transpose() * pointBiasAcceleration<S>(pinned::kHand, t) + out.G1;
  return out;
}

template <typename S>
DynamicsTerms<S> computeDynamicsTerms(const LinkTrig<S>& t, double rotor_scale = 1.0) {
  return computeDynamicsTerms<S>(t, pinnedMassDistribution(), rotor_scale);
}

template <typename S>
DynamicsTerms<S> computeDynamicsTerms(const Vec7<S>& q, const Vec7<S>& qd, double rotor_scale = 1.0) {
  return computeDynamicsTerms<S>(LinkTrig<S>(q, qd), rotor_scale);
}

// B: the six actuated coordinates come first, the torso pitch is unactuated.
template <typename S>
Vec7<S> inputForce(const Vec6<S>& u) {
  Vec7<S> f;
  f.template head<kNumActuated>() = u;
  f[kTorsoPitch] = S(0.0);
  return f;
}
inline Eigen::Matrix<double, kNumCoords, kNumActuated> inputMatrix() {
  Eigen::Matrix<double, kNumCoords, kNumActuated> b = Eigen::Matrix<double, kNumCoords, kNumActuated>::Zero();
  b.template topRows<kNumActuated>().setIdentity();
  return b;
}

template <typename S>
S kineticEnergy(const Vec7<S>& q, const Vec7<S>& qd, double p) {
  const DynamicsTerms<S> d = computeDynamicsTerms<S>(q, qd);
  return S(0.5) * qd.dot(d.M(p) * qd);
}

// Relative to the stance toe's height (the ground).
template <typename S>
S potentialEnergy(const Vec7<S>& q, double p) {
  const LinkTrig<S> t(q, Vec7<S>::Zero());
  return distributionPotential<S>(pinnedMassDistribution().first_moment, t) +
         p * params::kGravity * pointPosition<S>(pinned::kHand, t)[1];
}

// Center of mass of robot plus payload, as coefficients relative to the stance toe.
inline PointCoefficients centerOfMassCoefficients(double p) {
  const MassDistribution& d = pinnedMassDistribution();
  PointCoefficients c;
  for (int l = 0; l < kNumLinks; ++l) c.c[l] = (d.first_moment[l] + p * pinned::kHand.c[l]) / (d.mass_kg + p);
  return c;
}

// Accelerations only (no reaction), for integrators. u: joint torques (friction already taken off).
template <typename S>
Vec7<S> forwardDynamics(const Vec7<S>& q, const Vec7<S>& qd, const Vec6<S>& u, double p) {
  const DynamicsTerms<S> d = computeDynamicsTerms<S>(q, qd);
  return d.M(p).llt().solve(inputForce<S>(u) - d.h(p));
}

template <typename S>
struct StanceSolution {
  Vec7<S> qdd;
  Vec2<S> ground_reaction;  // force of the ground on the stance toe (x, z), N
};

// Accelerations and the stance-foot ground reaction for joint torques u, the toe held pinned.
// The reaction is Newton's law for the whole robot: F = m (a_com + g e_z).
template <typename S>
StanceSolution<S> solveStance(const Vec7<S>& q, const Vec7<S>& qd, const Vec6<S>& u, double p) {
  const LinkTrig<S> t(q, qd);
  const DynamicsTerms<S> d = computeDynamicsTerms<S>(t);
  StanceSolution<S> s;
  s.qdd = d.M(p).llt().solve(inputForce<S>(u) - d.h(p));
  const PointCoefficients com = centerOfMassCoefficients(p);
  const double mass = pinnedMassDistribution().mass_kg + p;
  Vec2<S> a_com = pointJacobian<S>(com, t) * s.qdd + pointBiasAcceleration<S>(com, t);
  a_com[1] += params::kGravity;
  s.ground_reaction = mass * a_com;
  return s;
}

}  // namespace biped
