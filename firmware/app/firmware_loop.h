// The firmware process's loop: a hard timed loop on absolute CLOCK_MONOTONIC deadlines (or one
// tick per received state in lockstep), reading the newest valid state from the mailbox,
// running FirmwareCore, publishing the command, and status and timing messages.
// After start() returns, a tick allocates nothing.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "app/firmware_core.h"
#include "app/lcm_io.h"
#include "app/loop_timing.h"

namespace biped {

enum class ClockMode { kTimed, kLockstep };

struct LoopConfig {
  std::string lcm_url;
  std::string channel_prefix;
  double rate_hz = 1000.0;
  ClockMode clock = ClockMode::kTimed;
  double duration_s = 0.0;  // 0: until stopped
  FirmwareConfig firmware;
};

class FirmwareLoop {
 public:
  FirmwareLoop(const GaitParameters* library, int count, std::uint64_t library_hash, const LoopConfig& config);
  ~FirmwareLoop();

  bool start(std::string& error);  // LCM set up, receive thread running
  void run(const std::atomic<bool>& keep_running);  // returns at the end of duration or when asked
  void stop();

  const LoopTiming& timing() const { return timing_; }
  const InputValidator& validator() const { return validator_; }
  const FirmwareCore& core() const { return core_; }
  std::int64_t publishFailures() const { return publish_failures_; }
  std::int64_t ticks() const { return timing_.ticks(); }
  // Counters that add up: received = valid + drops; ticks = with + without a new state;
  // valid = ticks with a new state + superseded (+ at most one still unread at the end).
  std::int64_t statesReceived() const { return receiver_.received(); }
  std::thread::native_handle_type receiveThread() { return receiver_.threadHandle(); }
  std::int64_t ticksWithNewState() const { return ticks_with_new_state_; }
  std::int64_t statesSuperseded() const { return states_superseded_; }
  // Runs one tick now (the tests drive the loop by hand).
  void tickOnce(std::int64_t now_ns);

 private:
  void publishStatus(std::int64_t now_ns);
  void publishTiming(std::int64_t now_ns);

  LoopConfig config_;
  std::uint64_t library_hash_;
  StateMailbox<ReceivedState> mailbox_;
  InputValidator validator_;
  LcmStateReceiver receiver_;
  LcmPublisher publisher_;
  FirmwareCore core_;
  LoopTiming timing_;
  std::uint64_t mailbox_version_ = 0;
  ReceivedState latest_{};
  std::int64_t command_seq_ = 0, status_seq_ = 0, timing_seq_ = 0;
  std::int64_t last_status_ns_ = 0, last_timing_ns_ = 0;
  std::int64_t publish_failures_ = 0;
  std::int64_t ticks_with_new_state_ = 0;
  std::int64_t states_superseded_ = 0;  // overwritten in the mailbox before a tick read them
  std::string state_channel_, command_channel_, status_channel_, timing_channel_;
};

}  // namespace biped
