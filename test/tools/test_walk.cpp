// Walking on the reference plant with the compiled library, and the walk tool's interface.
#include <gtest/gtest.h>

#include <cstdio>

#include "common/json_read.h"
#include "gait_library.h"
#include "support/run_command.h"
#include "support/sanitizer_scale.h"
#include "walk/walk_session.h"

namespace biped {
namespace {

TEST(Walk, EveryControllerWalks20StepsAtItsNominalMass) {
  const int steps = test::scaledCount(20, 4);
  for (int r = 0; r < gains::kGaitCount; ++r) {
    walk::WalkOptions o;
    o.steps = steps;
    o.controller = r;
    o.payload = plant::PayloadSchedule(gains::kGaits[r].nominal_payload_kg);
    const walk::WalkResult res = walk::runWalk(gains::kGaits, gains::kGaitCount, o);
    EXPECT_FALSE(res.fell) << "controller " << r << ": " << res.fall_reason;
    EXPECT_EQ(res.steps_completed, steps);
    ASSERT_FALSE(res.steps.empty());
    const walk::StepReport& last = res.steps.back();
    std::printf("controller %d: %.3f J/step, %.4f m, %.4f s, fixed-point distance %.2e (firmware, 1 kHz)\n", r,
                last.energy_J, last.length_m, last.duration_s, last.fixed_point_distance);
    EXPECT_LT(last.fixed_point_distance, 0.05);  // 1 kHz zero-order hold settles near the orbit
    EXPECT_EQ(last.controller_index, r);
  }
}

TEST(Walk, IdealControlStaysOnTheFixedPoint) {
  for (int r : {0, gains::kGaitCount - 1}) {
    walk::WalkOptions o;
    o.steps = test::scaledCount(20, 4);
    o.controller = r;
    o.mode = walk::ControlMode::kIdeal;
    o.payload = plant::PayloadSchedule(gains::kGaits[r].nominal_payload_kg);
    const walk::WalkResult res = walk::runWalk(gains::kGaits, gains::kGaitCount, o);
    ASSERT_FALSE(res.fell) << res.fall_reason;
    EXPECT_LT(res.steps.back().fixed_point_distance, 1e-6);
  }
}

TEST(WalkTool, JsonAndExitCodes) {
  const std::string bin = WALK_BIN;
  const std::string json_path = testing::TempDir() + "walk_test.json";
  const test::CommandResult ok = test::runCommand(bin + " --steps 3 --controller 0 --quiet --json " + json_path);
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  nlohmann::json doc;
  std::string error;
  ASSERT_TRUE(json::readFile(json_path, doc, error)) << error;
  EXPECT_EQ(doc.at("steps_completed").get<int>(), 3);
  EXPECT_FALSE(doc.at("fell").get<bool>());
  ASSERT_EQ(doc.at("steps").size(), 3u);
  for (const auto& step : doc.at("steps")) EXPECT_GT(step.at("energy_J").get<double>(), 0.0);
  for (const char* bad : {" --steps 0", " --controller 99", " --plant nowhere", " --payload-kg nan", " --bogus",
                          " --payload-schedule 3:0.1,2:0.2", " --control-mode magic", " --friction -1",
                          " --supervisor nope", " --supervisor bracket --random-switching 3"}) {
    EXPECT_EQ(test::runCommand(bin + bad + " 2>/dev/null").exit_code, 2) << bad;
  }
  // Ground too slippery for the gait's friction ratio (0.46): the stance foot slips, exit code 3.
  const test::CommandResult fall = test::runCommand(bin + " --steps 20 --controller 0 --friction 0.3 --quiet");
  EXPECT_NE(fall.output.find("FELL: stance foot slip"), std::string::npos) << fall.output;
  EXPECT_EQ(fall.exit_code, 3) << fall.output;
}

}  // namespace
}  // namespace biped
