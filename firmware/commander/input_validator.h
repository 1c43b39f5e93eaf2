// Validates every state the firmware receives: it must decode, be finite, lie in the joints'
// physical range (angles, rates, the gyro's and accelerometer's full scale), and be newer (sequence and time) than the last accepted one by a plausible
// amount. Each rejection is counted by reason; nothing invalid reaches the control loop.
//
// Plausibility: a sequence number may advance by at most kSeqSlack plus one per kMinPeriodNs of
// wall time since the last accepted state (no publisher runs faster than 10 kHz), and sensor time
// by at most kMaxTickUs per sequence step (no publisher runs slower than 500 Hz) plus
// kUtimeSlackUs. One foreign message (seq 2^62, utime 1e14 us) is thus dropped and the genuine
// stream goes on.
//
// Resynchronization: once no state was accepted for resync_after_ns (the firmware's --stale-ms),
// a message that fails the ordering checks starts a candidate stream; after kResyncMessages
// consecutive messages that are plausible successors of each other, the candidate becomes the
// stream (a restarted publisher, seq back to 1). Candidate messages before that are dropped as
// kResyncing. No new message field is needed.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

#include "sensing/sensed_state.h"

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
  kSeqJump = 8,
  kUtimeJump = 9,
  kResyncing = 10,
  kUnauthenticated = 11,  // the firmware has a key and the state's signature fails (LcmStateReceiver)
};
inline constexpr int kNumDropReasons = 12;
const char* dropReasonName(DropReason r);

struct ReceivedState {
  SensedState state;
  std::int64_t seq = 0;
  std::int64_t utime = 0;
  std::int64_t received_ns = 0;  // CLOCK_MONOTONIC at reception
};

class InputValidator {
 public:
  static constexpr std::int64_t kSeqSlack = 1000;
  static constexpr std::int64_t kMinPeriodNs = 100'000;  // 10 kHz
  static constexpr std::int64_t kMaxTickUs = 2000;       // 500 Hz
  static constexpr std::int64_t kUtimeSlackUs = 100'000;
  static constexpr int kResyncMessages = 3;

  explicit InputValidator(std::int64_t resync_after_ns = 20'000'000) : resync_after_ns_(resync_after_ns) {}
  void setResyncAfter(std::int64_t ns) { resync_after_ns_ = ns; }

  // Checks a decoded state; on success remembers its seq/time. Thread: the receive thread only.
  bool accept(const ReceivedState& s);
  void countDrop(DropReason r) { drops_[static_cast<int>(r)].fetch_add(1, std::memory_order_relaxed); }
  // Forget the ordering history.
  void resetOrdering() { have_last_ = false; }

  std::int64_t drops(DropReason r) const { return drops_[static_cast<int>(r)].load(std::memory_order_relaxed); }
  std::int64_t totalDrops() const;
  std::int64_t accepted() const { return accepted_.load(std::memory_order_relaxed); }
  std::int64_t resyncs() const { return resyncs_.load(std::memory_order_relaxed); }

 private:
  struct Last {
    std::int64_t seq = 0, utime = 0, received_ns = 0;
  };
  // Why s cannot follow `last`, or kOther if it can.
  static DropReason ordering(const Last& last, const ReceivedState& s);
  bool resync(const ReceivedState& s);

  std::array<std::atomic<std::int64_t>, kNumDropReasons> drops_{};
  std::atomic<std::int64_t> accepted_{0};
  std::atomic<std::int64_t> resyncs_{0};
  std::int64_t resync_after_ns_;
  bool have_last_ = false;
  Last last_;
  int candidate_count_ = 0;
  Last candidate_;
};

}  // namespace biped
