// Walks on the ODE plant with robot profiles: deterministic for a seed (same seed, the same
// per-step JSON; another seed, another), and the ideal profile draws nothing from its seed.
#include <gtest/gtest.h>

#include <sstream>

#include "gait_library.h"
#include "walk/walk_session.h"

namespace biped::walk {
namespace {

std::string walkJson(const sim::RobotProfileOptions& robot, std::uint64_t seed, int steps = 8) {
  WalkOptions o;
  o.plant = "ode";
  o.payload = plant::PayloadSchedule(0.25);
  o.steps = steps;
  o.supervisor.mode = SupervisorMode::kBracket;
  o.robot = sim::drawRobotProfile(robot, seed);
  WalkResult r = runWalk(gains::kGaits, gains::kGaitCount, o);
  r.wall_seconds = 0.0;  // the only field that may differ
  std::ostringstream out;
  writeWalkJson(out, o, r);
  return out.str();
}

TEST(RobotWalks, SameSeedSameWalkOtherSeedAnother) {
  sim::RobotProfileOptions realistic;
  realistic.profile = "realistic";
  realistic.groups = sim::kAllGroups;
  const std::string a = walkJson(realistic, 4), b = walkJson(realistic, 4), c = walkJson(realistic, 5);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(RobotWalks, IdealProfileDoesNotDependOnTheSeed) {
  WalkOptions o;
  o.plant = "ode";
  o.payload = plant::PayloadSchedule(0.25);
  o.steps = 6;
  o.supervisor.mode = SupervisorMode::kBracket;
  const WalkResult plain = runWalk(gains::kGaits, gains::kGaitCount, o);
  o.robot = sim::drawRobotProfile(sim::RobotProfileOptions{}, 77);  // ideal: the seed changes nothing
  const WalkResult ideal = runWalk(gains::kGaits, gains::kGaitCount, o);
  ASSERT_EQ(plain.steps.size(), ideal.steps.size());
  for (std::size_t k = 0; k < plain.steps.size(); ++k) {
    EXPECT_EQ(plain.steps[k].energy_J, ideal.steps[k].energy_J);
    EXPECT_EQ(plain.steps[k].controller_index, ideal.steps[k].controller_index);
  }
}

TEST(RobotWalks, ProfilesNeedTheOdePlant) {
  WalkOptions o;
  o.plant = "reference";
  o.steps = 1;
  sim::RobotProfileOptions r;
  r.groups = sim::kGroupImu;
  o.robot = sim::drawRobotProfile(r);
  EXPECT_THROW(runWalk(gains::kGaits, gains::kGaitCount, o), std::invalid_argument);
}

}  // namespace
}  // namespace biped::walk
