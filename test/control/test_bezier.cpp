// Bezier evaluation: endpoint interpolation, endpoint slopes, and derivatives against differences.
#include <gtest/gtest.h>

#include "control/bezier.h"

namespace biped {
namespace {

TEST(Bezier, InterpolatesEndpointsWithKnownSlopes) {
  const double a[6] = {0.3, -0.1, 0.8, 0.2, -0.4, 0.5};
  const int m = 5;
  EXPECT_NEAR(bezier<double>(a, m, 0.0).value, a[0], 1e-15);
  EXPECT_NEAR(bezier<double>(a, m, 1.0).value, a[5], 1e-15);
  EXPECT_NEAR(bezier<double>(a, m, 0.0).d1, m * (a[1] - a[0]), 1e-13);
  EXPECT_NEAR(bezier<double>(a, m, 1.0).d1, m * (a[5] - a[4]), 1e-13);
  EXPECT_NEAR(bezier<double>(a, m, 0.0).d2, m * (m - 1) * (a[2] - 2 * a[1] + a[0]), 1e-12);
}

TEST(Bezier, DerivativesMatchFiniteDifferences) {
  const double a[8] = {0.1, 0.7, -0.3, 0.4, 0.9, -0.2, 0.05, 0.3};
  for (int m = 1; m <= 7; ++m) {
    for (double s : {0.0, 0.13, 0.5, 0.77, 1.0, 1.05}) {
      const double e = 1e-6;
      const BezierValue<double> b = bezier<double>(a, m, s);
      EXPECT_NEAR(b.d1, (bezier<double>(a, m, s + e).value - bezier<double>(a, m, s - e).value) / (2 * e), 1e-7);
      EXPECT_NEAR(b.d2, (bezier<double>(a, m, s + e).d1 - bezier<double>(a, m, s - e).d1) / (2 * e), 1e-6);
    }
  }
}

TEST(Bezier, ConstantCoefficientsGiveConstantCurve) {
  const double a[6] = {0.4, 0.4, 0.4, 0.4, 0.4, 0.4};
  for (double s : {0.0, 0.3, 0.9}) {
    EXPECT_NEAR(bezier<double>(a, 5, s).value, 0.4, 1e-15);
    EXPECT_NEAR(bezier<double>(a, 5, s).d1, 0.0, 1e-14);
  }
}

}  // namespace
}  // namespace biped
