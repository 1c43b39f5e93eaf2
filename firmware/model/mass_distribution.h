// The robot's mass distribution in link-direction form, computed once from the parameter table.
//
// For bodies b with COM coefficients c_b (relative to some origin), masses m_b and inertias I_b:
//   K  = sum_b m_b c_b c_b^T   (7x7, link space)
//   mc = sum_b m_b c_b         (first moment)
// With these, M = A^T (K o cos(phi_j - phi_k) + diag(I)) A: no per-body loop at run time.
#pragma once

#include "model/body_points.h"
#include "model/coordinates.h"

namespace biped {

struct MassDistribution {
  Eigen::Matrix<double, kNumLinks, kNumLinks> K;
  Eigen::Matrix<double, kNumLinks, 1> first_moment;
  Eigen::Matrix<double, kNumLinks, 1> link_inertia;
  double mass_kg;
};

inline Eigen::Matrix<double, kNumLinks, 1> asVector(const PointCoefficients& p) {
  return Eigen::Map<const Eigen::Matrix<double, kNumLinks, 1>>(p.c.data());
}

// No bodies yet: the sums start at zero.
inline MassDistribution emptyMassDistribution() {
  MassDistribution d;
  d.K.setZero();
  d.first_moment.setZero();
  d.link_inertia.setZero();
  d.mass_kg = 0.0;
  return d;
}

// One body's terms: mass m at COM coefficients c (relative to the distribution's origin), with
// inertia I about its COM, carried by link `link`.
inline void addBody(MassDistribution& d, LinkId link, double mass_kg, const PointCoefficients& com,
                    double inertia_kgm2) {
  const auto c = asVector(com);
  d.K += mass_kg * c * c.transpose();
  d.first_moment += mass_kg * c;
  d.link_inertia[link] += inertia_kgm2;
  d.mass_kg += mass_kg;
}

// origin_from_hip: the origin's coefficients relative to the hip (zero for the hip itself).
inline MassDistribution makeMassDistribution(const PointCoefficients& origin_from_hip) {
  MassDistribution d = emptyMassDistribution();
  for (const BodyDescription& b : kBodies)
    addBody(d, b.link, b.mass_kg, b.com_from_hip.minus(origin_from_hip), b.inertia_kgm2);
  return d;
}

// Built on first use (no heap: fixed-size members, function-local statics).
inline const MassDistribution& pinnedMassDistribution() {
  static const MassDistribution d = makeMassDistribution(hip_relative::kStanceToe);
  return d;
}
inline const MassDistribution& hipMassDistribution() {
  static const MassDistribution d = makeMassDistribution(hip_relative::kHip);
  return d;
}

}  // namespace biped
