// The firmware's tick, independent of transport and clock: walking with the supervisor while
// valid states arrive, safe mode when they stop, and a documented re-entry.
//
// Safe mode: entered when no valid state arrived for stale_ms. The command is zero torque
// (default) or joint damping u = -D qd computed only from fresh states. Re-entry: after
// reentry_ticks consecutive ticks with a fresh valid state, walking restarts: the stance leg is the
// foot whose contact switch is closed (left if both or neither), the last active controller is
// kept and the supervisor's search restarts from the full range.
#pragma once

#include <cstdint>

#include "app/input_validator.h"
#include "control/walking_controller.h"

namespace biped {

enum class FirmwareMode : std::int8_t { kWaiting = 0, kWalking = 1, kSafe = 2 };
enum class SafeAction : std::int8_t { kZeroTorque = 0, kDamping = 1 };

// Default staleness limits. Timed loop: 20 ms, 20 ticks at 1 kHz. Lockstep: simulated time only
// advances when the plant steps, so a wall-clock gap says nothing about the robot and a busy
// machine (a plant preempted for 20 ms) must not look like a dead plant.
inline constexpr double kTimedStaleMs = 20.0;
inline constexpr double kLockstepStaleMs = 500.0;

struct FirmwareConfig {
  SupervisorConfig supervisor;
  int initial_controller = 0;
  double stale_ms = kTimedStaleMs;
  int reentry_ticks = 10;
  SafeAction safe_action = SafeAction::kZeroTorque;
  double damping_Nms = 2.0;
};

class FirmwareCore {
 public:
  FirmwareCore(const GaitParameters* library, int count, const FirmwareConfig& config);

  struct Output {
    MotorCommand command;
    FirmwareMode mode;
    int controller;
    bool touchdown;    // a step ended this tick
    bool mode_changed;
    std::int64_t state_seq;  // the state the command answers (0 before the first)
  };

  // fresh: a new valid state this tick, or nullptr. now_ns: CLOCK_MONOTONIC.
  Output tick(const ReceivedState* fresh, std::int64_t now_ns);

  FirmwareMode mode() const { return mode_; }
  std::int64_t safeModeEntries() const { return safe_entries_; }
  // Time from the last valid state to the tick that entered safe mode (last entry, and the
  // longest over all entries), ms; 0 before the first entry. Bounded by stale_ms + one tick.
  double lastSafeEntryAfterMs() const { return last_safe_entry_after_ms_; }
  double maxSafeEntryAfterMs() const { return max_safe_entry_after_ms_; }
  const WalkingController& walking() const { return walking_; }
  const FirmwareConfig& config() const { return config_; }

 private:
  void startWalking(const SensedState& s);
  MotorCommand safeCommand(const ReceivedState* fresh) const;

  FirmwareConfig config_;
  WalkingController walking_;
  FirmwareMode mode_ = FirmwareMode::kWaiting;
  bool have_valid_ = false;
  std::int64_t last_valid_ns_ = 0;
  std::int64_t last_seq_ = 0;
  int consecutive_fresh_ = 0;
  std::int64_t safe_entries_ = 0;
  double last_safe_entry_after_ms_ = 0.0, max_safe_entry_after_ms_ = 0.0;
  MotorCommand held_{};
};

}  // namespace biped
