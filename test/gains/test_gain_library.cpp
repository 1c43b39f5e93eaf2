// The gain library as compiled and as stored: tables and header agree, the hash is right, every
// gait is impact invariant, and its stored multipliers are recomputed within tolerance.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "control/gait_hash.h"
#include "control/phase.h"
#include "gait_library.h"
#include "hzd/closed_loop_check.h"
#include "hzd/gait_table.h"
#include "support/sanitizer_scale.h"

namespace biped {
namespace {

std::vector<hzd::GaitTable> storedTables() {
  std::vector<std::string> paths;
  for (const auto& e : std::filesystem::directory_iterator(GAINS_DIR)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("gait_", 0) == 0 && e.path().extension() == ".json") paths.push_back(e.path().string());
  }
  std::sort(paths.begin(), paths.end());
  std::vector<hzd::GaitTable> tables;
  for (const std::string& p : paths) {
    hzd::GaitTable t;
    std::string error;
    EXPECT_TRUE(hzd::readGaitTable(p, t, error)) << error;
    tables.push_back(t);
  }
  return tables;
}

TEST(GainLibrary, HeaderMatchesTablesAndHash) {
  const std::vector<hzd::GaitTable> tables = storedTables();
  ASSERT_EQ(static_cast<int>(tables.size()), gains::kGaitCount);
  EXPECT_EQ(gaitLibraryHash(gains::kGaits, gains::kGaitCount), gains::kLibraryHash);
  for (int r = 0; r < gains::kGaitCount; ++r) {
    const GaitParameters& c = gains::kGaits[r];
    const GaitParameters& t = tables[r].gait;
    EXPECT_EQ(c.nominal_payload_kg, t.nominal_payload_kg);
    if (r > 0) {
      EXPECT_GT(c.nominal_payload_kg, gains::kGaits[r - 1].nominal_payload_kg);
    }
    for (int i = 0; i < kNumActuated; ++i)
      for (int k = 0; k <= c.degree; ++k) EXPECT_EQ(c.alpha[i][k], t.alpha[i][k]);
    for (int i = 0; i < 2 * kNumCoords; ++i) EXPECT_EQ(c.fixed_point[i], t.fixed_point[i]);
    EXPECT_TRUE(tables[r].feasible);
    EXPECT_TRUE(tables[r].closed_loop_ok);
  }
}

TEST(GainLibrary, EveryGaitIsImpactInvariant) {
  for (int r = 0; r < gains::kGaitCount; ++r) {
    const GaitParameters& g = gains::kGaits[r];
    // Pre-impact configuration and velocity direction from the constraints alone.
    const DesiredOutputs end = desiredOutputs(g, g.theta_minus);
    Vec7<double> q, qd;
    q.head<6>() = end.hd;
    q[kTorsoPitch] = torsoPitchForTheta(g.theta_minus, q[kStanceHip], q[kStanceKnee]);
    qd.head<6>() = end.dhd;
    qd[kTorsoPitch] = 1.0 - qd[kStanceHip] - 0.5 * qd[kStanceKnee];
    const Vec2<double> toe = pointPosition<double>(pinned::kSwingToe, LinkTrig<double>(q, qd));
    EXPECT_NEAR(toe[1], 0.0, 1e-9) << "controller " << r << ": swing toe not on the ground at theta-";
    EXPECT_GT(toe[0], 0.1);
    const ImpactResult<double> im = impactMap<double>(q, qd, g.nominal_payload_kg);
    const DesiredOutputs start = desiredOutputs(g, g.theta_plus);
    EXPECT_NEAR(stanceLegAngle<double>(im.q_post), g.theta_plus, 1e-9);
    EXPECT_LT((im.q_post.head<6>() - start.hd).cwiseAbs().maxCoeff(), 1e-9) << "controller " << r;
    const double dtheta_plus = stanceLegAngle<double>(im.qd_post);
    EXPECT_GT(dtheta_plus, 0.0);
    EXPECT_LT((im.qd_post.head<6>() / dtheta_plus - start.dhd).cwiseAbs().maxCoeff(), 1e-7) << "controller " << r;
    EXPECT_GT(im.old_stance_toe_velocity[1], 0.0);
  }
}

TEST(GainLibrary, StoredMultipliersAreRecomputed) {
  const std::vector<hzd::GaitTable> tables = storedTables();
  // Sanitizer builds: the lightest and the heaviest gait (each takes over a minute there).
  const std::size_t stride = test::kSanitizerBuild && tables.size() > 1 ? tables.size() - 1 : 1;
  for (std::size_t i = 0; i < tables.size(); i += stride) {
    const hzd::GaitTable& t = tables[i];
    const hzd::DesignResult d = hzd::evaluateDesign(t.settings, t.design_variables);
    EXPECT_TRUE(d.feasible) << t.gait.nominal_payload_kg << " kg: violation " << d.max_violation;
    EXPECT_NEAR(d.orbit.multiplier, t.restricted_multiplier, 1e-9);
    EXPECT_LT(t.restricted_multiplier, 1.0);
    const hzd::ClosedLoopCheck c = hzd::checkClosedLoop(
        t.gait, Eigen::Map<const hzd::PostImpactState>(t.gait.fixed_point), t.gait.nominal_payload_kg);
    ASSERT_TRUE(c.ok) << c.failure;
    std::printf("%5.0f g: restricted %.6f (stored %.6f), full-order radius %.6f (stored %.6f)\n",
                t.gait.nominal_payload_kg * 1000, d.orbit.multiplier, t.restricted_multiplier, c.spectral_radius,
                t.spectral_radius);
    EXPECT_NEAR(c.spectral_radius, t.spectral_radius, 1e-4);
    EXPECT_LT(c.spectral_radius, 1.0);
  }
}

// The reader names the file and what is wrong instead of reading a missing field as zero.
TEST(GainLibrary, BrokenTablesAreRefusedWithTheReason) {
  std::ifstream in(std::string(GAINS_DIR) + "/gait_200g.json");
  std::stringstream whole;
  whole << in.rdbuf();
  const std::string good = whole.str();
  const std::string path = testing::TempDir() + "broken_gait.json";
  auto readAfter = [&](const std::string& from, const std::string& to, std::string& error) {
    std::string text = good;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(path) << text;
    hzd::GaitTable t;
    return hzd::readGaitTable(path, t, error);
  };
  std::string error;
  ASSERT_TRUE(readAfter("", "", error)) << error;
  EXPECT_FALSE(readAfter("\"kd\"", "\"kd_renamed\"", error));
  EXPECT_NE(error.find("broken_gait.json"), std::string::npos) << error;
  EXPECT_NE(error.find("kd"), std::string::npos) << error;
  EXPECT_FALSE(readAfter("\"feasible\": true", "\"feasible\": \"yes\"", error));
  EXPECT_NE(error.find("boolean"), std::string::npos) << error;
  EXPECT_FALSE(readAfter("{", "[", error));
  EXPECT_NE(error.find("broken_gait.json"), std::string::npos) << error;
}

}  // namespace
}  // namespace biped
