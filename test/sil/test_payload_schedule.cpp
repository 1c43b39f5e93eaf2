// Payload schedules: the step-boundary syntax as before, and changes within a step.
#include <gtest/gtest.h>

#include <string>

#include "payload_schedule.h"

namespace biped::plant {
namespace {

PayloadSchedule parsed(const std::string& spec) {
  PayloadSchedule s;
  std::string error;
  EXPECT_TRUE(PayloadSchedule::parse(spec, s, error)) << spec << ": " << error;
  return s;
}

TEST(PayloadSchedule, StepBoundariesAsBefore) {
  const PayloadSchedule s = parsed("0:0,10:0.3,25:0.05");
  EXPECT_EQ(s.massAtStep(9), 0.0);
  EXPECT_EQ(s.massAtStep(10), 0.3);
  EXPECT_EQ(s.massAt(10, 0.5), 0.3);
  EXPECT_EQ(s.massAtStep(25), 0.05);
  EXPECT_FALSE(s.changesWithinSteps());
  EXPECT_EQ(s.describe(), "0:0,10:0.3,25:0.05");
  EXPECT_EQ(parsed("0.25").describe(), "0:0.25");
  EXPECT_EQ(parsed("5:0.1").describe(), "0:0,5:0.1");  // no payload before the first change
}

TEST(PayloadSchedule, ChangesWithinAStep) {
  const PayloadSchedule s = parsed("0:0.1,10+0.38:0.3,10+0.6:0,12:0.2");
  EXPECT_TRUE(s.changesWithinSteps());
  EXPECT_EQ(s.massAt(10, 0.0), 0.1);
  EXPECT_EQ(s.massAt(10, 0.379), 0.1);
  EXPECT_EQ(s.massAt(10, 0.38), 0.3);
  EXPECT_EQ(s.massAt(10, 0.7), 0.0);
  EXPECT_EQ(s.massAtStep(11), 0.0);  // a change late in step 10 holds from step 11's start
  EXPECT_EQ(s.massAtStep(12), 0.2);
  EXPECT_EQ(s.describe(), "0:0.1,10+0.38:0.3,10+0.6:0,12:0.2");
  EXPECT_EQ(parsed(s.describe()).describe(), s.describe());
  // A time past the step's end: in effect from the next step's start.
  EXPECT_EQ(parsed("0:0,3+2:0.25").massAtStep(4), 0.25);
}

TEST(PayloadSchedule, RejectsBadEntries) {
  PayloadSchedule s;
  std::string error;
  for (const char* bad : {"", "x", "1.5:0.2", "-1:0.2", "3+-0.1:0.2", "3+x:0.2", "0:0,5:6", "0:0,5:0.1,5:0.2",
                          "0:0,5+0.3:0.1,5+0.2:0.2", "0:0,5+0.3:0.1,5:0.2"})
    EXPECT_FALSE(PayloadSchedule::parse(bad, s, error)) << bad;
  EXPECT_TRUE(PayloadSchedule::parse("0:0,5:0.1,5+0.2:0.2", s, error)) << error;
}

}  // namespace
}  // namespace biped::plant
