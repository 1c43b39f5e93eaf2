// The speed x mass library as stored and as compiled (tools/make-speed-library): every table is a
// verified design and is its row of gains/speed/speed_library.h exactly; the library reaches
// below 0.3 m/s, where the realistic robots walk the slowest gait fast; and the design limits the
// tool passes hzd-design (a looser convergence test) are recorded and stop a converged design
// early without changing it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hzd/gait_design.h"
#include "hzd/gait_table.h"
#include "speed/speed_library.h"

namespace biped {
namespace {

// Field by field (a byte compare would also compare the padding after the degree).
bool sameGait(const GaitParameters& a, const GaitParameters& b) {
  bool same = a.nominal_payload_kg == b.nominal_payload_kg && a.degree == b.degree && a.theta_plus == b.theta_plus &&
              a.theta_minus == b.theta_minus && a.kp == b.kp && a.kd == b.kd && a.step_duration_s == b.step_duration_s;
  for (int i = 0; i < kNumActuated; ++i)
    for (int k = 0; k <= kMaxBezierDegree; ++k) same = same && a.alpha[i][k] == b.alpha[i][k];
  for (int i = 0; i < 2 * kNumCoords; ++i) same = same && a.fixed_point[i] == b.fixed_point[i];
  return same;
}

TEST(SpeedLibraryTables, EveryTableIsVerifiedAndIsItsRowExactly) {
  int found = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(GAINS_DIR) + "/speed")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("gait_v", 0) != 0 || e.path().extension() != ".json") continue;
    hzd::GaitTable t;
    std::string error;
    ASSERT_TRUE(hzd::readGaitTable(e.path().string(), t, error)) << error;
    EXPECT_TRUE(t.feasible && t.closed_loop_ok) << name;
    EXPECT_LT(t.spectral_radius, 1.0) << name;
    int row = -1, gait = -1;
    for (int k = 0; k < gains::kSpeedCount; ++k)
      if (std::abs(gains::kSpeeds[k] - t.settings.min_speed_mps) < 1e-9) row = k;
    for (int r = 0; r < gains::kGaitCount; ++r)
      if (gains::kGaits[r].nominal_payload_kg == t.gait.nominal_payload_kg) gait = r;
    ASSERT_GE(row, 0) << name << ": no row at its speed";
    ASSERT_GE(gait, 0) << name << ": no controller of its mass";
    EXPECT_TRUE(sameGait(gains::kSpeedRows[row][gait], t.gait)) << name;
    ++found;
  }
  // Every row but the mass library's comes from a table.
  EXPECT_EQ(found, (gains::kSpeedCount - 1) * gains::kGaitCount);
}

TEST(SpeedLibraryTables, SpansPointTwoToPointNineMetresASecond) {
  // Issue 23: the realistic robots walk the 0.3 m/s gait 10-15% fast, so the regulator needs slower gaits.
  EXPECT_LE(gains::kSpeeds[0], 0.2 + 1e-9);
  EXPECT_GE(gains::kSpeeds[gains::kSpeedCount - 1], 0.9 - 1e-9);
}

std::string written(const hzd::GaitTable& t) {
  std::ostringstream o;
  hzd::writeGaitTable(o, t);
  return o.str();
}

TEST(SpeedLibraryTables, ALooserCostToleranceIsRecordedAndDefaultTablesStayAsTheyWere) {
  hzd::GaitTable t;
  std::string error;
  ASSERT_TRUE(hzd::readGaitTable(std::string(GAINS_DIR) + "/gait_200g.json", t, error)) << error;
  EXPECT_EQ(t.settings.cost_tolerance, hzd::DesignSettings{}.cost_tolerance);  // the mass library's
  EXPECT_EQ(written(t).find("cost_tolerance"), std::string::npos);
  t.settings.cost_tolerance = 1e-5;
  const std::string text = written(t);
  ASSERT_NE(text.find("cost_tolerance"), std::string::npos);
  const std::string path = testing::TempDir() + "loose_gait.json";
  std::ofstream(path) << text;
  hzd::GaitTable back;
  ASSERT_TRUE(hzd::readGaitTable(path, back, error)) << error;
  EXPECT_EQ(back.settings.cost_tolerance, 1e-5);
}

TEST(SpeedLibraryTables, ALooserCostToleranceStopsAConvergedDesignEarlierWithTheSameGait) {
  // One continuation step of the library, 0.6 -> 0.7 m/s at 0 g, with the tool's limits and with
  // hzd-design's defaults.
  hzd::GaitTable seed;
  std::string error;
  ASSERT_TRUE(hzd::readGaitTable(std::string(GAINS_DIR) + "/gait_000g.json", seed, error)) << error;
  hzd::DesignSettings strict;
  strict.payload_kg = 0.0;
  strict.min_speed_mps = 0.7;
  strict.max_speed_mps = 0.7005;
  hzd::DesignSettings loose = strict;
  loose.cost_tolerance = 1e-5;
  loose.max_inner_iterations = 50;
  const hzd::DesignResult a = hzd::designGait(strict, seed.design_variables, nullptr);
  const hzd::DesignResult b = hzd::designGait(loose, seed.design_variables, nullptr);
  ASSERT_TRUE(a.feasible && b.feasible);
  std::printf("0.7 m/s from 0.6: defaults %d updates, %d Ceres iterations; tool's limits %d, %d\n", a.outer_iterations,
              a.ceres_iterations, b.outer_iterations, b.ceres_iterations);
  EXPECT_LT(b.ceres_iterations, a.ceres_iterations);
  const double cost_a = a.orbit.cost_u2 / a.orbit.shape.step_length,
               cost_b = b.orbit.cost_u2 / b.orbit.shape.step_length;
  EXPECT_NEAR(cost_b / cost_a, 1.0, 1e-4);
  EXPECT_NEAR(b.orbit.multiplier, a.orbit.multiplier, 1e-4);
}

}  // namespace
}  // namespace biped
