// Validates every state the firmware receives: it must decode, be finite, lie in the joints'
// physical range (angles, rates, the gyro's and accelerometer's full scale), and be newer (sequence and time) than the last accepted one. Each rejection
// is counted by reason; nothing invalid reaches the control loop.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

#include "io/sensed_state.h"

namespace biped {

enum class DropReason : int {
  kDecode = 0,
  kNotFinite = 1,
  kOutOfRange = 2,
  kStaleTime = 3,
  kRepeatedSeq = 4,
  kOldSeq = 5,
  kWrongSize = 6,
  kOther = 7,
};
inline constexpr int kNumDropReasons = 8;
const char* dropReasonName(DropReason r);

struct ReceivedState {
  SensedState state;
  std::int64_t seq = 0;
  std::int64_t utime = 0;
  std::int64_t received_ns = 0;  // CLOCK_MONOTONIC at reception
};

class InputValidator {
 public:
  // Checks a decoded state; on success remembers its seq/time. Thread: the receive thread only.
  bool accept(const ReceivedState& s);
  void countDrop(DropReason r) { drops_[static_cast<int>(r)].fetch_add(1, std::memory_order_relaxed); }
  // Forget the ordering history (a restarted publisher).
  void resetOrdering() { have_last_ = false; }

  std::int64_t drops(DropReason r) const { return drops_[static_cast<int>(r)].load(std::memory_order_relaxed); }
  std::int64_t accepted() const { return accepted_.load(std::memory_order_relaxed); }

 private:
  std::array<std::atomic<std::int64_t>, kNumDropReasons> drops_{};
  std::atomic<std::int64_t> accepted_{0};
  bool have_last_ = false;
  std::int64_t last_seq_ = 0;
  std::int64_t last_utime_ = 0;
};

}  // namespace biped
