// Measures how deep the control loop's stack goes: before the loop, paint() fills a region below
// the caller's frame with a pattern; after it, the deepest overwritten byte gives the high-water
// mark. A measurement, not a guard: a loop that went deeper than the painted region reports the
// whole region (kPaintBytes) and `overflowed()`.
#pragma once

#include <cstddef>
#include <cstdint>

namespace biped {

class StackWatermark {
 public:
  static constexpr std::size_t kPaintBytes = 128 * 1024;

  // Call from the function that then runs the loop, so the painted region is where the loop's
  // call tree will live.
  void paint();
  // Bytes below the caller's frame that were written since paint() (0 before paint()).
  std::size_t highWaterBytes() const;
  bool overflowed() const { return highWaterBytes() >= kPaintBytes; }

 private:
  std::uintptr_t low_ = 0;   // lowest painted address
  std::uintptr_t high_ = 0;  // one past the highest painted address (about the caller's sp)
};

}  // namespace biped
