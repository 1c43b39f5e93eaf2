// The firmware's tick, independent of transport and clock: the safety state machine of
// docs/safety.md around the walking controller.
//
//   WAITING --arm--> RAMP_IN --ramp_ms--> WALKING
//   RAMP_IN/WALKING --trip (incl. stale)--> SAFE --arm--> RAMP_IN
//
// Arming: an arm request is accepted on a tick with a fresh valid state, a stream that is not
// stale and a state that trips nothing; it restarts stepping (stance leg from the contact
// switches, the last controller kept, the supervisor's search restarted) and ramps the torque in
// over ramp_ms of sensor time. A request expires after arm_valid_ms unless it came from
// --arm-at-start. Every trip is latched: only a new arming leaves SAFE.
// Safe output (also in WAITING): joint damping u = -D qd from the newest state while the stream
// is fresh; zero torque once it is stale (nothing is known about the robot then).
#pragma once

#include <array>
#include <cstdint>

#include "commander/input_validator.h"
#include "commander/trip_monitor.h"
#include "walking/walking_controller.h"

namespace biped {

enum class FirmwareMode : std::int8_t { kWaiting = 0, kWalking = 1, kSafe = 2, kRampIn = 3 };
enum class SafeAction : std::int8_t { kZeroTorque = 0, kDamping = 1 };
const char* firmwareModeName(FirmwareMode m);
// The stance leg an arming starts on: the right leg if only its switch is closed, else the left.
// (walk arms the same way, tools/walk/walk_session.cpp.)
inline Leg armingStance(const SensedState& s) {
  return s.foot_contact[kRightLeg] && !s.foot_contact[kLeftLeg] ? kRightLeg : kLeftLeg;
}

// Default staleness limits. Timed loop: 20 ms, 20 ticks at 1 kHz. Lockstep: simulated time only
// advances when the plant steps, so a wall-clock gap says nothing about the robot and a busy
// machine (a plant preempted for 20 ms) must not look like a dead plant.
inline constexpr double kTimedStaleMs = 20.0;
inline constexpr double kLockstepStaleMs = 500.0;

struct FirmwareConfig {
  SupervisorConfig supervisor;
  EstimationSettings estimation;
  int initial_controller = 0;
  double stale_ms = kTimedStaleMs;
  // Staleness counts the loop's own time only: each tick adds at most this much (0: no cap) to
  // the silence since the last valid state. A machine stall that froze the loop too (a 20 ms
  // preemption on a busy host) then does not look like a dead stream; in the timed loop it is
  // two periods, in lockstep uncapped (the wait for a state is the measure).
  double stale_tick_cap_ms = 0.0;
  SafeAction safe_action = SafeAction::kDamping;
  double damping_Nms = 2.0;
  double ramp_ms = 50.0;        // torque ramp-in after arming, sensor time
  double arm_valid_ms = 500.0;  // an arm request not accepted by then expires
  bool arm_at_start = false;    // a standing arm request from start-up until the first arming
  TripLimits trips;
  // The commissioned robot (--robot-file, commander/robot_file.h); nullptr: the nominal model. Must
  // outlive the core.
  const RobotIdentity* robot = nullptr;
  // --speed: the speed x mass library (gains/speed/) walked from the first step at initial_speed_mps,
  // and the operator's speed commands (WALK_COMMAND) taken; nullptr: the mass library's one speed,
  // and speed commands are refused. Must outlive the core.
  const SpeedLibrary* speed_library = nullptr;
  double initial_speed_mps = 0.0;
  SpeedRegulatorSettings speed_regulator;
};

class FirmwareCore {
 public:
  FirmwareCore(const GaitParameters* library, int count, const FirmwareConfig& config);

  struct Output {
    MotorCommand command;
    FirmwareMode mode;
    int controller;
    bool touchdown;  // a step ended this tick
    bool mode_changed;
    Trip trip;               // the trip that fired this tick (kNone mostly)
    bool damping;            // safe output is damping (else zero torque), when not walking
    std::int64_t state_seq;  // the state the command answers (0 before the first)
  };

  // fresh: a new valid state this tick, or nullptr. now_ns: CLOCK_MONOTONIC.
  Output tick(const ReceivedState* fresh, std::int64_t now_ns);

  // Events from the loop and the bus, taken into account at the next tick.
  void requestArm(std::int64_t now_ns);
  void requestDisarm() { disarm_requested_ = true; }
  // An operator's speed (m/s, already checked against the library's range by the receiver): the
  // gaits' speed from the next step on, approached at the regulator's acceleration limit. Ignored
  // without a speed library.
  void commandSpeed(double speed_mps) {
    if (config_.speed_library == nullptr) return;
    walking_.commandSpeed(speed_mps);
  }
  bool takesSpeedCommands() const { return config_.speed_library != nullptr; }
  // The speed range a command must lie in (0, 0 without a speed library).
  double minSpeed() const { return takesSpeedCommands() ? config_.speed_library->minSpeed() : 0.0; }
  double maxSpeed() const { return takesSpeedCommands() ? config_.speed_library->maxSpeed() : 0.0; }
  void reportFault(Trip t) { pending_fault_ = t; }      // overruns, clock and receive errors
  Trip pendingFault() const { return pending_fault_; }  // what the next tick will take (recorded for replay)

  FirmwareMode mode() const { return mode_; }
  std::int64_t safeModeEntries() const { return safe_entries_; }
  std::int64_t trips(Trip t) const { return trip_counts_[static_cast<int>(t)]; }
  Trip lastTrip() const { return last_trip_; }
  Trip firstTrip() const { return first_trip_; }  // the first trip since start-up
  // Sensor time (s) of the newest state when the first and the last trip fired (-1: none yet), so
  // a run's report can tell a trip mid-walk from the stale trip after the plant stopped.
  double firstTripSensorTime() const { return first_trip_time_s_; }
  double lastTripSensorTime() const { return last_trip_time_s_; }
  std::int64_t armings() const { return armings_; }
  std::int64_t armsExpired() const { return arms_expired_; }
  std::int64_t armsIgnored() const { return arms_ignored_; }  // while armed already
  // Requests that waited for lack of an absolute pitch reference (StateEstimator::hasPitchReference).
  std::int64_t armsWithoutPitchReference() const { return arms_without_pitch_reference_; }
  // Ticks in a row with a stream that is not stale (saturates, never overflows).
  std::int64_t freshTicks() const { return fresh_ticks_; }
  // Time from the last valid state to the tick that entered safe mode on staleness (last entry,
  // and the longest over all entries), ms; 0 before the first. Bounded by stale_ms + one tick.
  double lastSafeEntryAfterMs() const { return last_safe_entry_after_ms_; }
  double maxSafeEntryAfterMs() const { return max_safe_entry_after_ms_; }
  const WalkingController& walking() const { return walking_; }
  const TripMonitor& monitor() const { return monitor_; }
  const FirmwareConfig& config() const { return config_; }
  // Tests: forge a long-running counter to show it saturates instead of overflowing.
  void forgeFreshTicksForTest(std::int64_t v) { fresh_ticks_ = v; }

 private:
  void arm(const ReceivedState& s);
  void trip(Trip t, std::int64_t now_ns);
  MotorCommand safeCommand(bool stale) const;

  FirmwareConfig config_;
  WalkingController walking_;
  TripMonitor monitor_;
  FirmwareMode mode_ = FirmwareMode::kWaiting;
  bool have_valid_ = false;
  ReceivedState latest_{};
  std::int64_t last_valid_ns_ = 0;
  std::int64_t last_tick_ns_ = 0, silent_ns_ = 0;  // loop time without a valid state
  std::int64_t fresh_ticks_ = 0;
  bool arm_pending_ = false, arm_standing_ = false, disarm_requested_ = false;
  std::int64_t arm_expires_ns_ = 0;
  Trip pending_fault_ = Trip::kNone;
  double ramp_start_s_ = 0;
  std::int64_t safe_entries_ = 0, armings_ = 0, arms_expired_ = 0, arms_ignored_ = 0;
  std::int64_t arms_without_pitch_reference_ = 0;
  bool arm_refused_noted_ = false;
  std::array<std::int64_t, kNumTrips> trip_counts_{};
  Trip last_trip_ = Trip::kNone;
  Trip first_trip_ = Trip::kNone;
  double first_trip_time_s_ = -1.0, last_trip_time_s_ = -1.0;
  double last_safe_entry_after_ms_ = 0.0, max_safe_entry_after_ms_ = 0.0;
  MotorCommand held_{};
};

}  // namespace biped
