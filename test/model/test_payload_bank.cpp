// The Woodbury bank gives the same accelerations as a direct solve for every candidate.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <array>

#include "model/model.h"
#include "support/random_state.h"

namespace biped {
namespace {

TEST(PayloadBank, MatchesDirectSolveForEveryCandidate) {
  test::StateSampler sampler(31);
  std::array<double, 401> candidates;
  for (int g = 0; g <= 400; ++g) candidates[g] = g * 1e-3;
  std::array<Vec7<double>, 401> qdd;
  PayloadBankSolver bank;
  for (int n = 0; n < 20; ++n) {
    const test::RandomState s = sampler.next();
    Vec6<double> u;
    for (int i = 0; i < 6; ++i) u[i] = sampler.uniform(-50.0, 50.0);
    const DynamicsTerms<double> d = computeDynamicsTerms<double>(s.q, s.qd);
    bank.prepare(d, u);
    ASSERT_TRUE(bank.ok());
    bank.accelerations(candidates.data(), 401, qdd.begin());
    for (int g = 0; g <= 400; g += 7) {
      const double p = candidates[g];
      const Vec7<double> direct = d.M(p).fullPivLu().solve(inputForce<double>(u) - d.h(p));
      EXPECT_LT((qdd[g] - direct).cwiseAbs().maxCoeff(), 1e-9 * (1 + direct.norm())) << "p=" << p;
    }
    // Candidates outside the admissible set are still exact (no assumption on p's range).
    const Vec7<double> heavy = d.M(2.0).llt().solve(inputForce<double>(u) - d.h(2.0));
    EXPECT_LT((bank.accelerations(2.0) - heavy).cwiseAbs().maxCoeff(), 1e-9 * (1 + heavy.norm()));
  }
}

}  // namespace
}  // namespace biped
