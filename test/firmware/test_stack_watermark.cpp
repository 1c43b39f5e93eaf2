// The stack watermark measures what a call tree really used: a function with a known local
// array must show up with at least that many bytes, and nothing before anything ran.
#include <gtest/gtest.h>

#include "platform/stack_watermark.h"

namespace {

__attribute__((noinline)) int useStack(std::size_t bytes) {
  volatile unsigned char local[16 * 1024];
  for (std::size_t i = 0; i < bytes && i < sizeof local; ++i) local[i] = static_cast<unsigned char>(i);
  return local[bytes / 2];
}

}  // namespace

TEST(StackWatermark, ZeroBeforePaint) {
  biped::StackWatermark w;
  EXPECT_EQ(w.highWaterBytes(), 0u);
}

TEST(StackWatermark, SeesADeepCall) {
#ifdef BIPED_SANITIZER_BUILD
  GTEST_SKIP() << "ASan/TSan keep locals off the native stack";
#endif
  biped::StackWatermark w;
  w.paint();
  const std::size_t idle = w.highWaterBytes();
  EXPECT_LT(idle, 1024u);  // paint() itself returned; only the check's own frames
  EXPECT_GE(useStack(16 * 1024), 0);
  const std::size_t deep = w.highWaterBytes();
  EXPECT_GE(deep, 16u * 1024u);
  EXPECT_LT(deep, 20u * 1024u);
  EXPECT_FALSE(w.overflowed());
}
