// The actuators in the canonical model: the reflected rotor inertia sits on the actuated
// coordinates of M and of the impact map's extended M, the kinetic energy and the impact carry
// it, and nominal friction is a smooth, dissipative joint torque with the table's numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "model/model.h"
#include "support/random_state.h"

namespace biped {
namespace {

TEST(Actuators, ReflectedInertiaFromTheTable) {
  // RABBIT: 50^2 * 3.32e-4 = 0.83 kg m^2; the arm (project choice): 100^2 * 1.8e-5 = 0.18.
  EXPECT_NEAR(params::kLegActuator.reflectedInertia(), 0.83, 1e-12);
  EXPECT_NEAR(params::kArmActuator.reflectedInertia(), 0.18, 1e-12);
  const Vec6<double> j = reflectedRotorInertia();
  for (int c : {kStanceHip, kStanceKnee, kSwingHip, kSwingKnee}) EXPECT_DOUBLE_EQ(j[c], 0.83);
  for (int c : {kShoulder, kElbow}) EXPECT_DOUBLE_EQ(j[c], 0.18);
}

TEST(Actuators, RotorInertiaIsOnTheActuatedDiagonalOfMAndOfTheExtendedM) {
  test::StateSampler sampler(31);
  const Vec6<double> j = reflectedRotorInertia();
  for (int n = 0; n < 50; ++n) {
    const test::RandomState s = sampler.next();
    const LinkTrig<double> t(s.q, s.qd);
    const Mat7<double> dM = computeDynamicsTerms<double>(t, 1.0).M0 - computeDynamicsTerms<double>(t, 0.0).M0;
    const Mat9<double> dMe = computeExtendedTerms<double>(t, 0.2, 1.0).M - computeExtendedTerms<double>(t, 0.2, 0.0).M;
    Mat7<double> expected = Mat7<double>::Zero();
    expected.diagonal().head<kNumActuated>() = j;
    EXPECT_LT((dM - expected).cwiseAbs().maxCoeff(), 1e-12);
    Mat9<double> expected_e = Mat9<double>::Zero();
    expected_e.diagonal().head<kNumActuated>() = j;
    EXPECT_LT((dMe - expected_e).cwiseAbs().maxCoeff(), 1e-12);
    // Half a scale, half the inertia (the design's continuation).
    const Mat7<double> half = computeDynamicsTerms<double>(t, 0.5).M0 - computeDynamicsTerms<double>(t, 0.0).M0;
    EXPECT_LT((half - 0.5 * expected).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(Actuators, KineticEnergyCarriesTheRotors) {
  test::StateSampler sampler(32);
  const Vec6<double> j = reflectedRotorInertia();
  for (int n = 0; n < 20; ++n) {
    const test::RandomState s = sampler.next();
    const DynamicsTerms<double> without = computeDynamicsTerms<double>(s.q, s.qd, 0.0);
    const double rotors = 0.5 * (j.array() * s.qd.head<kNumActuated>().array().square()).sum();
    EXPECT_NEAR(kineticEnergy<double>(s.q, s.qd, 0.1), 0.5 * s.qd.dot(without.M(0.1) * s.qd) + rotors, 1e-9);
  }
}

// The rotors change the impact: the post-impact rates differ, the impact is still dissipative
// with the rotors' energy counted, and the generalized momentum of the unactuated coordinate (the
// angular momentum about the new stance toe, which the rotors do not carry) is conserved.
TEST(Actuators, ImpactMapWithRotors) {
  test::StateSampler sampler(33);
  int compared = 0;
  for (int n = 0; n < 100; ++n) {
    test::RandomState s = sampler.next();
    const double half = sampler.uniform(0.15, 0.35);
    s.q[kTorsoPitch] = sampler.uniform(-0.2, 0.2);
    s.q[kStanceKnee] = s.q[kSwingKnee] = sampler.uniform(0.0, 0.3);
    s.q[kStanceHip] = -s.q[kTorsoPitch] - half - 0.5 * s.q[kStanceKnee];
    s.q[kSwingHip] = -s.q[kTorsoPitch] + half - 0.5 * s.q[kSwingKnee];
    const double p = sampler.uniform(0.0, 0.4);
    const ImpactResult<double> with = impactMap<double>(s.q, s.qd, p, 1.0);
    const ImpactResult<double> without = impactMap<double>(s.q, s.qd, p, 0.0);
    const LinkTrig<double> t(s.q, s.qd);
    const Vec9<double> v_pre = extendedVelocity<double>(t, s.qd);
    const Mat9<double> M = computeExtendedTerms<double>(t, p, 1.0).M;
    const double T_pre = 0.5 * v_pre.dot(M * v_pre);
    const double T_post = 0.5 * with.qd_extended_post.dot(M * with.qd_extended_post);
    EXPECT_LE(T_post, T_pre * (1 + 1e-12));
    // Momentum balance of the impact: M (v+ - v-) = E^T F, so the rows E^T leaves out (the
    // unactuated pitch's momentum about the toe) keep their value; check the full balance.
    const Mat29<double> E = extendedPointJacobian<double>(hip_relative::kSwingToe, t);
    const Vec9<double> residual = M * (with.qd_extended_post - v_pre) - E.transpose() * with.impulse;
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-9 * (1 + with.impulse.norm()));
    if ((with.qd_post - without.qd_post).norm() > 1e-3) ++compared;
  }
  EXPECT_GT(compared, 90);  // the rotors matter for the impact
}

TEST(Actuators, NominalFrictionIsSmoothCoulombPlusViscousAndDissipative) {
  // Well above the smoothing rate: Coulomb plus viscous from the table.
  EXPECT_NEAR(jointFriction<double>(params::kLegActuator, 2.0), 1.5 + 0.3 * 2.0, 1e-9);
  EXPECT_NEAR(jointFriction<double>(params::kLegActuator, -2.0), -(1.5 + 0.3 * 2.0), 1e-9);
  EXPECT_NEAR(jointFriction<double>(params::kArmActuator, 1.0), 0.2 + 0.05, 1e-9);
  EXPECT_DOUBLE_EQ(jointFriction<double>(params::kLegActuator, 0.0), 0.0);
  EXPECT_NEAR(jointFriction<double>(params::kLegActuator, 2.0, 1.3), 1.3 * (1.5 + 0.6), 1e-9);
  // Continuous through zero (smooth sign), and always opposing the motion.
  const double eps = params::kFrictionSmoothing_radps;
  EXPECT_NEAR(jointFriction<double>(params::kLegActuator, eps), 1.5 * std::tanh(1.0) + 0.3 * eps, 1e-12);
  for (double w = -5.0; w <= 5.0; w += 0.01) EXPECT_GE(jointFriction<double>(params::kLegActuator, w) * w, 0.0);
  Vec7<double> qd;
  qd << 1, -1, 2, -2, 1, -1, 3;
  const Vec6<double> f = nominalJointFriction(qd);
  EXPECT_NEAR(f[kShoulder], jointFriction<double>(params::kArmActuator, 1.0), 1e-15);
  EXPECT_NEAR(f[kSwingKnee], jointFriction<double>(params::kLegActuator, -2.0), 1e-15);
}

}  // namespace
}  // namespace biped
