// The settled monitoring level under noise (the restart rule's reference): a median of the last
// windows, so one disturbed window barely moves it and has left it a few windows later.
#include <gtest/gtest.h>

#include "supervisor/settled_level.h"

namespace biped {
namespace {

TEST(SettledLevel, MedianOfTheLastWindows) {
  SettledLevel s;
  EXPECT_EQ(s.median(), 0.0);
  s.add(3.0);
  EXPECT_EQ(s.median(), 3.0);
  s.add(1.0);
  EXPECT_EQ(s.median(), 1.0);  // the lower middle one of two
  s.add(2.0);
  EXPECT_EQ(s.median(), 2.0);
}

TEST(SettledLevel, OneDisturbedWindowFallsBackOut) {
  SettledLevel s;
  for (int i = 0; i < SettledLevel::kWindows; ++i) s.add(2.5e-4);
  s.add(5e-3);  // a disturbed step
  EXPECT_EQ(s.median(), 2.5e-4);
  for (int i = 0; i < SettledLevel::kWindows - 1; ++i) s.add(2.6e-4);
  EXPECT_EQ(s.median(), 2.6e-4);
  s.add(2.6e-4);  // the disturbed window has left
  EXPECT_EQ(s.count(), SettledLevel::kWindows);
  s.reset();
  EXPECT_EQ(s.count(), 0);
}

}  // namespace
}  // namespace biped
