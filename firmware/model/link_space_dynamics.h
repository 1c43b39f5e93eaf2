// Mass matrix, velocity product and gravity of a mass distribution, in link-direction form.
// Shared by the pinned (7) and extended (9) models.
#pragma once

#include "model/mass_distribution.h"
#include "model/planar_kinematics.h"
#include "model/robot_parameters.h"

namespace biped {

// A^T (K o cos(phi_j - phi_k) + diag(I)) A
template <typename S>
Mat7<S> distributionMassMatrix(const Eigen::Matrix<double, 7, 7>& K, const Eigen::Matrix<double, 7, 1>& inertia,
                               const LinkTrig<S>& t) {
  Mat7<S> x;
  for (int j = 0; j < kNumLinks; ++j) {
    x(j, j) = S(K(j, j) + inertia[j]);
    for (int k = j + 1; k < kNumLinks; ++k) {
      x(j, k) = K(j, k) * (t.cos_phi[j] * t.cos_phi[k] + t.sin_phi[j] * t.sin_phi[k]);
      x(k, j) = x(j, k);
    }
  }
  return linkToCoordMatrix<S>(x);
}

// C(q, qd) qd = A^T x,  x_j = -sum_k K_jk sin(phi_k - phi_j) omega_k^2
template <typename S>
Vec7<S> distributionVelocityProduct(const Eigen::Matrix<double, 7, 7>& K, const LinkTrig<S>& t) {
  Vec7<S> w2 = t.omega.cwiseProduct(t.omega);
  Vec7<S> x;
  for (int j = 0; j < kNumLinks; ++j) {
    S acc(0.0);
    for (int k = 0; k < kNumLinks; ++k) {
      if (k == j || K(j, k) == 0.0) continue;
      acc -= K(j, k) * (t.sin_phi[k] * t.cos_phi[j] - t.cos_phi[k] * t.sin_phi[j]) * w2[k];
    }
    x[j] = acc;
  }
  return linkToCoordForce<S>(x);
}

// dV/dq for V = g * sum_b m_b z_b:  A^T (-g mc o sin(phi))
template <typename S>
Vec7<S> distributionGravity(const Eigen::Matrix<double, 7, 1>& first_moment, const LinkTrig<S>& t) {
  Vec7<S> x;
  for (int j = 0; j < kNumLinks; ++j) x[j] = -params::kGravity * first_moment[j] * t.sin_phi[j];
  return linkToCoordForce<S>(x);
}

// V = g * sum_b m_b z_b relative to the origin's height.
template <typename S>
S distributionPotential(const Eigen::Matrix<double, 7, 1>& first_moment, const LinkTrig<S>& t) {
  S v(0.0);
  for (int j = 0; j < kNumLinks; ++j) v += params::kGravity * first_moment[j] * t.cos_phi[j];
  return v;
}

}  // namespace biped
