// The HZD control law on the compiled library: zero outputs on the orbit, exact output dynamics
// y'' = -kp y - kd y' off it, saturation, no heap.
#include <gtest/gtest.h>

#include "control/hzd_control_law.h"
#include "control/phase.h"
#include "gait_library.h"
#include "model/dynamics.h"
#include "support/allocation_counter.h"

namespace biped {
namespace {

Vec7<double> fixedQ(const GaitParameters& g) { return Eigen::Map<const Vec7<double>>(g.fixed_point); }
Vec7<double> fixedQd(const GaitParameters& g) { return Eigen::Map<const Vec7<double>>(g.fixed_point + kNumCoords); }

TEST(ControlLaw, OutputsVanishOnTheOrbit) {
  for (int r = 0; r < gains::kGaitCount; ++r) {
    const GaitParameters& g = gains::kGaits[r];
    const ControlOutput c = hzdControl(g, fixedQ(g), fixedQd(g));
    ASSERT_TRUE(c.valid);
    EXPECT_LT(c.y.cwiseAbs().maxCoeff(), 1e-9) << "controller " << r;
    EXPECT_LT(c.dy.cwiseAbs().maxCoeff(), 1e-7) << "controller " << r;
    EXPECT_NEAR(c.s, 0.0, 1e-9);
  }
}

TEST(ControlLaw, ProducesTheCommandedOutputDynamics) {
  const GaitParameters& g = gains::kGaits[0];
  Vec7<double> q = fixedQ(g), qd = fixedQd(g);
  q[kSwingKnee] += 0.02;  // off the constraint surface
  qd[kStanceHip] -= 0.1;
  const ControlOutput c = hzdControl(g, q, qd);
  ASSERT_TRUE(c.valid);
  ASSERT_FALSE(c.saturated);
  // Apply u to the model at the nominal payload (the joints get it less the nominal friction it
  // compensates) and differentiate y twice numerically.
  const double p = g.nominal_payload_kg;
  auto outputs = [&](const Vec7<double>& qq) {
    const double theta = stanceLegAngle<double>(qq);
    return Vec6<double>(qq.head<6>() - desiredOutputs(g, theta).hd);
  };
  const DynamicsTerms<double> d = computeDynamicsTerms<double>(q, qd);
  EXPECT_LT((c.friction - nominalJointFriction(qd)).cwiseAbs().maxCoeff(), 1e-15);
  const Vec7<double> qdd =
      d.M(p).llt().solve(inputForce<double>(Vec6<double>(c.u - nominalJointFriction(qd))) - d.h(p));
  const double e = 1e-4;
  auto at = [&](double t) { return Vec7<double>(q + qd * t + 0.5 * qdd * t * t); };
  const Vec6<double> ydd = (outputs(at(e)) - 2 * outputs(at(0)) + outputs(at(-e))) / (e * e);
  const Vec6<double> expected = -g.kp * c.y - g.kd * c.dy;
  EXPECT_LT((ydd - expected).cwiseAbs().maxCoeff(), 1e-3 * (1 + expected.cwiseAbs().maxCoeff()));
}

TEST(ControlLaw, SaturatesAtTheActuatorLimits) {
  const GaitParameters& g = gains::kGaits[0];
  Vec7<double> q = fixedQ(g);
  q[kStanceKnee] += 1.0;
  q[kShoulder] -= 1.0;
  const ControlOutput c = hzdControl(g, q, fixedQd(g));
  EXPECT_TRUE(c.saturated);
  const Vec6<double> lim = torqueLimits();
  for (int i = 0; i < 6; ++i) EXPECT_LE(std::abs(c.u[i]), lim[i]);
}

TEST(ControlLaw, AllocatesNothing) {
  const GaitParameters& g = gains::kGaits[gains::kGaitCount - 1];
  Vec7<double> q = fixedQ(g), qd = fixedQd(g);
  double sink = 0.0;
  test::AllocationScope scope;
  for (int i = 0; i < 1000; ++i) {
    q[kTorsoPitch] += 1e-5;
    sink += hzdControl(g, q, qd).u[0];
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace biped
