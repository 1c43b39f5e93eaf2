// Positions, Jacobians and J-dot-qdot of points written as link-direction combinations.
#pragma once

#include <cmath>

#include "model/body_points.h"
#include "model/coordinates.h"

namespace biped {

// Sines and cosines of the absolute link angles, and the link rates, computed once per state.
template <typename S>
struct LinkTrig {
  Vec7<S> sin_phi;
  Vec7<S> cos_phi;
  Vec7<S> omega;  // absolute link angular rates

  LinkTrig(const Vec7<S>& q, const Vec7<S>& qd) {
    using std::cos;
    using std::sin;
    const Vec7<S> phi = linkAngles<S>(q);
    for (int l = 0; l < kNumLinks; ++l) {
      sin_phi[l] = sin(phi[l]);
      cos_phi[l] = cos(phi[l]);
    }
    omega = linkAngles<S>(qd);  // the link-angle map is linear
  }
};

// Position relative to the base of the coefficients (hip or stance toe).
template <typename S>
Vec2<S> pointPosition(const PointCoefficients& p, const LinkTrig<S>& t) {
  Vec2<S> r = Vec2<S>::Zero();
  for (int l = 0; l < kNumLinks; ++l) {
    if (p.c[l] == 0.0) continue;
    r[0] += p.c[l] * t.sin_phi[l];
    r[1] += p.c[l] * t.cos_phi[l];
  }
  return r;
}

// d(position)/dq (2x7), the base held fixed.
template <typename S>
Mat27<S> pointJacobian(const PointCoefficients& p, const LinkTrig<S>& t) {
  Vec7<S> dx_dphi, dz_dphi;
  for (int l = 0; l < kNumLinks; ++l) {
    dx_dphi[l] = p.c[l] * t.cos_phi[l];
    dz_dphi[l] = -p.c[l] * t.sin_phi[l];
  }
  Mat27<S> j;
  j.row(0) = linkToCoordForce<S>(dx_dphi).transpose();
  j.row(1) = linkToCoordForce<S>(dz_dphi).transpose();
  return j;
}

// J-dot times q-dot: the point's acceleration when q-ddot is zero.
template <typename S>
Vec2<S> pointBiasAcceleration(const PointCoefficients& p, const LinkTrig<S>& t) {
  Vec2<S> a = Vec2<S>::Zero();
  for (int l = 0; l < kNumLinks; ++l) {
    if (p.c[l] == 0.0) continue;
    const S w2 = t.omega[l] * t.omega[l];
    a[0] -= p.c[l] * t.sin_phi[l] * w2;
    a[1] -= p.c[l] * t.cos_phi[l] * w2;
  }
  return a;
}

template <typename S>
Vec2<S> pointVelocity(const PointCoefficients& p, const LinkTrig<S>& t) {
  Vec2<S> v = Vec2<S>::Zero();
  for (int l = 0; l < kNumLinks; ++l) {
    if (p.c[l] == 0.0) continue;
    v[0] += p.c[l] * t.cos_phi[l] * t.omega[l];
    v[1] -= p.c[l] * t.sin_phi[l] * t.omega[l];
  }
  return v;
}

// Named points of the pinned model (origin at the stance toe).
namespace pinned {
inline constexpr PointCoefficients kHip = fromStanceToe(hip_relative::kHip);
inline constexpr PointCoefficients kSwingToe = fromStanceToe(hip_relative::kSwingToe);
inline constexpr PointCoefficients kHand = fromStanceToe(hip_relative::kHand);
inline constexpr PointCoefficients kShoulder = fromStanceToe(hip_relative::kShoulderJoint);
}  // namespace pinned

}  // namespace biped
