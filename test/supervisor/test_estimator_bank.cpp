// The estimator bank and supervisor on their own: ties, resets at impact, no heap.
#include <gtest/gtest.h>

#include "gait_library.h"
#include "supervisor/supervisor.h"
#include "support/allocation_counter.h"

namespace biped {
namespace {

Vec7<double> fixedQ() { return Eigen::Map<const Vec7<double>>(gains::kGaits[0].fixed_point); }
Vec7<double> fixedQd() { return Eigen::Map<const Vec7<double>>(gains::kGaits[0].fixed_point + 7); }

// Integrates the model carrying p_true for 0.1 s with a held input and feeds the bank each 1 ms.
void feedHeldInputWalk(EstimatorBank& bank, double p_true) {
  Vec7<double> q = fixedQ(), qd = fixedQd();
  const double dt = 1e-3;
  Vec6<double> u;
  u << 5, -3, 2, 1, 0.5, -0.2;
  for (int k = 0; k < 100; ++k) {
    const DynamicsTerms<double> d = computeDynamicsTerms<double>(q, qd);
    bank.update(d, qd, u, dt, 10.0, true);
    for (int s = 0; s < 10; ++s) {  // fine explicit steps with the held input
      const StanceSolution<double> st = solveStance<double>(q, qd, u, p_true);
      q += qd * 1e-4 + 0.5 * st.qdd * 1e-8;
      qd += st.qdd * 1e-4;
    }
  }
}

TEST(EstimatorBank, TiesGoToTheLighterCandidate) {
  EstimatorBank bank;
  const double c[4] = {0.3, 0.1, 0.2, 0.1};
  bank.reset(c, 4);  // all monitoring signals zero: a four-way tie
  EXPECT_EQ(bank.argmin(), 1);
  EXPECT_EQ(bank.second(), 3);
}

TEST(EstimatorBank, TheTrueModelPredictsAHeldInputExactly) {
  // Integrate the model with a held input and feed the bank: the true candidate's error stays
  // near zero and wrong candidates accumulate larger monitoring signals.
  EstimatorBank bank;
  const double c[3] = {0.0, 0.2, 0.4};
  bank.reset(c, 3);
  feedHeldInputWalk(bank, 0.2);
  EXPECT_EQ(bank.argmin(), 1);
  EXPECT_LT(bank.monitoring(1), 1e-3 * bank.monitoring(0));
  EXPECT_LT(bank.monitoring(1), 1e-3 * bank.monitoring(2));
}

// Each candidate p is predicted with the payload offset + gain x p: a robot whose estimate reads
// 0.05 + 1.5 p carrying 0.2 kg matches the candidate 0.1 kg, and offset 0, gain 1 is the candidate.
TEST(EstimatorBank, CandidatesArePredictedWithTheRobotsOffsetAndGain) {
  EstimatorBank bank;
  const double c[3] = {0.0, 0.1, 0.2};
  bank.reset(c, 3, 0.05, 1.5);
  EXPECT_EQ(bank.candidate(1), 0.1);
  EXPECT_NEAR(bank.modelPayload(1), 0.2, 1e-15);
  feedHeldInputWalk(bank, 0.2);
  EXPECT_EQ(bank.argmin(), 1);
  EXPECT_LT(bank.monitoring(1), 1e-3 * bank.monitoring(0));
  EstimatorBank plain;
  plain.reset(c, 3, 0.0, 1.0);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(plain.modelPayload(i), c[i]);
}

TEST(Supervisor, MonitoringResetsAtEveryStep) {
  SupervisorConfig cfg;
  cfg.mode = SupervisorMode::kBank9;
  Supervisor sup(gains::kGaits, gains::kGaitCount, cfg);
  sup.onStepStart();
  const DynamicsTerms<double> d = computeDynamicsTerms<double>(fixedQ(), fixedQd());
  Vec7<double> qd = fixedQd();
  for (int k = 0; k < 50; ++k) {
    qd[0] += 0.01;  // a motion no candidate predicts
    sup.update(d, qd, Vec6<double>::Zero(), 1e-3);
  }
  double total = 0;
  for (int i = 0; i < sup.bank().count(); ++i) total += sup.bank().monitoring(i);
  EXPECT_GT(total, 0.0);
  sup.onStepStart();
  for (int i = 0; i < sup.bank().count(); ++i) {
    EXPECT_EQ(sup.bank().monitoring(i), 0.0);
    EXPECT_EQ(sup.bank().errorNorm(i), 0.0);
  }
}

TEST(Supervisor, TickAllocatesNothingEvenWithTheDenseBank) {
  SupervisorConfig cfg;
  cfg.mode = SupervisorMode::kBank401;
  Supervisor sup(gains::kGaits, gains::kGaitCount, cfg);
  Vec7<double> q = fixedQ(), qd = fixedQd();
  test::AllocationScope scope;
  for (int step = 0; step < 3; ++step) {
    sup.onStepStart();
    for (int k = 0; k < 700; ++k) {
      q[kTorsoPitch] += 1e-5;
      sup.update(computeDynamicsTerms<double>(q, qd), qd, Vec6<double>::Constant(1.0), 1e-3);
    }
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(sup.windowClosed());
}

}  // namespace
}  // namespace biped
