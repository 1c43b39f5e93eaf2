// The extended (flight) model: q plus the hip's position (x, z), 9 coordinates, no contact.
// Used for the impact map and for independent checks of the pinned model's contact forces.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "model/dynamics.h"
#include "model/relabel.h"

namespace biped {

inline constexpr int kHipX = 7;
inline constexpr int kHipZ = 8;

template <typename S>
struct ExtendedTerms {
  Mat9<S> M;
  Vec9<S> h;  // velocity product and gravity
};

// Hip-relative mass distribution plus the payload at the hand.
inline MassDistribution hipMassDistributionWithPayload(double p) {
  MassDistribution d = hipMassDistribution();
  const auto c = asVector(hip_relative::kHand);
  d.K += p * c * c.transpose();
  d.first_moment += p * c;
  d.mass_kg += p;
  return d;
}

template <typename S>
ExtendedTerms<S> computeExtendedTerms(const LinkTrig<S>& t, double p, double rotor_scale = 1.0) {
  const MassDistribution d = hipMassDistributionWithPayload(p);
  ExtendedTerms<S> e;
  e.M.template topLeftCorner<7, 7>() = distributionMassMatrix<S>(d.K, d.link_inertia, t);
  addRotorInertia(e.M, rotor_scale);  // the rotors' momentum takes part in the impact
  // Coupling with the hip translation: sum_b m_b J_b^T, J_b's hip block being the identity.
  Vec7<S> cx, cz;
  for (int l = 0; l < kNumLinks; ++l) {
    cx[l] = d.first_moment[l] * t.cos_phi[l];
    cz[l] = -d.first_moment[l] * t.sin_phi[l];
  }
  e.M.template block<7, 1>(0, kHipX) = linkToCoordForce<S>(cx);
  e.M.template block<7, 1>(0, kHipZ) = linkToCoordForce<S>(cz);
  e.M.template block<2, 7>(kHipX, 0) = e.M.template block<7, 2>(0, kHipX).transpose();
  e.M.template bottomRightCorner<2, 2>() = d.mass_kg * Mat2<S>::Identity();

  e.h.template head<7>() = distributionVelocityProduct<S>(d.K, t) + distributionGravity<S>(d.first_moment, t);
  Vec2<S> hip_part = Vec2<S>::Zero();
  for (int l = 0; l < kNumLinks; ++l) {
    const S w2 = t.omega[l] * t.omega[l];
    hip_part[0] -= d.first_moment[l] * t.sin_phi[l] * w2;
    hip_part[1] -= d.first_moment[l] * t.cos_phi[l] * w2;
  }
  hip_part[1] += d.mass_kg * params::kGravity;
  e.h.template tail<2>() = hip_part;
  return e;
}

// Jacobian (2x9) of a hip-relative point in extended coordinates.
template <typename S>
Mat29<S> extendedPointJacobian(const PointCoefficients& from_hip, const LinkTrig<S>& t) {
  Mat29<S> j;
  j.template leftCols<7>() = pointJacobian<S>(from_hip, t);
  j.template rightCols<2>().setIdentity();
  return j;
}

// Extended velocity of a pinned-model state: the hip moves as the stance leg dictates.
template <typename S>
Vec9<S> extendedVelocity(const LinkTrig<S>& t, const Vec7<S>& qd) {
  Vec9<S> v;
  v.template head<7>() = qd;
  v.template tail<2>() = pointJacobian<S>(pinned::kHip, t) * qd;
  return v;
}

template <typename S>
struct ImpactResult {
  Vec7<S> q_post;                   // relabelled: the old swing leg is the new stance leg
  Vec7<S> qd_post;                  // relabelled
  Vec2<S> impulse;                  // ground impulse on the new stance toe (x, z), N s
  S friction_ratio;                 // |impulse_x| / impulse_z, negative when the normal impulse would pull
  Vec2<S> old_stance_toe_velocity;  // right after impact, world frame (positive z: lifting off)
  Vec9<S> qd_extended_post;         // before relabelling, for checks
};

// Rigid, perfectly inelastic impact of the swing toe; the old stance toe is released.
// Solves M_e (qd+ - qd-) = E^T F, E qd+ = 0 with E the swing toe's extended Jacobian.
template <typename S>
ImpactResult<S> impactMap(const Vec7<S>& q, const Vec7<S>& qd, double p, double rotor_scale = 1.0) {
  const LinkTrig<S> t(q, qd);
  const ExtendedTerms<S> e = computeExtendedTerms<S>(t, p, rotor_scale);
  const Vec9<S> v_pre = extendedVelocity<S>(t, qd);
  const Mat29<S> E = extendedPointJacobian<S>(hip_relative::kSwingToe, t);

  const Eigen::LLT<Mat9<S>> llt(e.M);
  const Eigen::Matrix<S, 9, 2> Minv_Et = llt.solve(E.transpose());
  const Mat2<S> schur = E * Minv_Et;
  ImpactResult<S> r;
  r.impulse = -schur.inverse() * (E * v_pre);
  const Vec9<S> v_post = v_pre + Minv_Et * r.impulse;
  r.qd_extended_post = v_post;
  using std::abs;
  r.friction_ratio = abs(r.impulse[0]) / r.impulse[1];
  r.old_stance_toe_velocity = extendedPointJacobian<S>(hip_relative::kStanceToe, t) * v_post;
  r.q_post = relabelLegs<S>(q);
  r.qd_post = relabelLegs<S>(Vec7<S>(v_post.template head<7>()));
  return r;
}

}  // namespace biped
