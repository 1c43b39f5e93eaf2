#include "platform/stack_watermark.h"

namespace biped {
namespace {

constexpr unsigned char kPattern = 0xA5;

// Sanitizers keep their own shadow state for stack frames: painting and reading dead stack must not
// be instrumented (the reading is deliberate and the numbers are only meaningful without them).
#define BIPED_NO_SANITIZE __attribute__((no_sanitize("address", "thread", "undefined")))

BIPED_NO_SANITIZE __attribute__((noinline)) void paintBelow(std::uintptr_t& low, std::uintptr_t& high) {
  volatile unsigned char region[StackWatermark::kPaintBytes];
  for (std::size_t i = 0; i < StackWatermark::kPaintBytes; ++i) region[i] = kPattern;
  low = reinterpret_cast<std::uintptr_t>(&region[0]);
  high = reinterpret_cast<std::uintptr_t>(&region[0]) + StackWatermark::kPaintBytes;
}

}  // namespace

void StackWatermark::paint() { paintBelow(low_, high_); }

BIPED_NO_SANITIZE std::size_t StackWatermark::highWaterBytes() const {
  if (low_ == 0) return 0;
  // The stack grows down: the first byte from the bottom that lost the pattern is the deepest use.
  // The painted region belongs to paintBelow()'s dead frame: its address is kept as an integer and
  // turned back into a pointer only here, for this volatile read; the lost provenance is intended.
  // NOLINTNEXTLINE(performance-no-int-to-ptr): deliberate read of dead stack, not an optimizable path.
  const volatile unsigned char* p = reinterpret_cast<const volatile unsigned char*>(low_);
  std::size_t untouched = 0;
  while (untouched < kPaintBytes && p[untouched] == kPattern) ++untouched;
  return kPaintBytes - untouched;
}

}  // namespace biped
