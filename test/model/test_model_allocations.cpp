// Evaluating the model allocates nothing: every quantity, the impact and the bank.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "model/model.h"
#include "support/allocation_counter.h"
#include "support/random_state.h"

namespace biped {
namespace {

TEST(AllocationCounter, SeesHeapAllocations) {
  test::AllocationScope scope;
  std::vector<double> v(100);
  Eigen::MatrixXd dynamic(9, 9);  // Eigen's aligned_malloc goes through malloc
  v[0] = static_cast<double>(dynamic.size());
  EXPECT_GE(scope.allocations(), 2u);
}

TEST(ModelAllocations, NoHeapAllocationWhileEvaluating) {
  test::StateSampler sampler(41);
  std::array<test::RandomState, 16> states;
  for (auto& s : states) s = sampler.next();
  std::array<double, 9> candidates{0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4};
  std::array<Vec7<double>, 9> qdd;
  (void)pinnedMassDistribution();  // built once at start-up, like the firmware does
  (void)hipMassDistribution();
  PayloadBankSolver bank;
  double sink = 0.0;

  test::AllocationScope scope;
  for (int rep = 0; rep < 100; ++rep) {
    for (const auto& s : states) {
      const LinkTrig<double> t(s.q, s.qd);
      const DynamicsTerms<double> d = computeDynamicsTerms<double>(t);
      const Vec6<double> u = Vec6<double>::Constant(1.0);
      const StanceSolution<double> st = solveStance<double>(s.q, s.qd, u, 0.2);
      const ImpactResult<double> im = impactMap<double>(s.q, s.qd, 0.2);
      bank.prepare(d, u);
      bank.accelerations(candidates.data(), 9, qdd.begin());
      sink += d.M(0.1)(0, 0) + st.ground_reaction[1] + im.impulse[1] + qdd[4][0] +
              kineticEnergy<double>(s.q, s.qd, 0.3) + potentialEnergy<double>(s.q, 0.3) +
              pointJacobian<double>(pinned::kSwingToe, t)(1, 2) +
              pointBiasAcceleration<double>(centerOfMassCoefficients(0.1), t)[0];
    }
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace biped
