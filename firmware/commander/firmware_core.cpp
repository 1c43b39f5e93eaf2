#include "commander/firmware_core.h"

#include <algorithm>
#include <limits>

namespace biped {

const char* firmwareModeName(FirmwareMode m) {
  switch (m) {
    case FirmwareMode::kWaiting:
      return "waiting";
    case FirmwareMode::kWalking:
      return "walking";
    case FirmwareMode::kSafe:
      return "safe";
    case FirmwareMode::kRampIn:
      return "ramp_in";
  }
  return "unknown";
}

FirmwareCore::FirmwareCore(const GaitParameters* library, int count, const FirmwareConfig& config)
    : config_(config),
      walking_(library, count, config.supervisor, config.initial_controller, kLeftLeg, TouchdownSettings{},
               config.estimation),
      monitor_(config.trips),
      arm_pending_(config.arm_at_start),
      arm_standing_(config.arm_at_start) {
  walking_.setRobot(config.robot);
  if (config.speed_library) {
    walking_.setSpeedLibrary(config.speed_library);
    walking_.setSpeedRegulator(config.speed_regulator);
    walking_.commandSpeed(config.initial_speed_mps);
  }
}

void FirmwareCore::requestArm(std::int64_t now_ns) {
  if (mode_ == FirmwareMode::kWalking || mode_ == FirmwareMode::kRampIn) {
    ++arms_ignored_;
    return;
  }
  arm_pending_ = true;
  arm_refused_noted_ = false;
  arm_expires_ns_ = now_ns + static_cast<std::int64_t>(config_.arm_valid_ms * 1e6);
}

void FirmwareCore::arm(const ReceivedState& s) {
  const Leg stance = armingStance(s.state);
  const int controller = armings_ == 0 ? config_.initial_controller : walking_.active();
  walking_.restart(controller, stance);
  monitor_.restart(s.state.time_s);
  ramp_start_s_ = s.state.time_s;
  mode_ = config_.ramp_ms > 0 ? FirmwareMode::kRampIn : FirmwareMode::kWalking;
  arm_pending_ = arm_standing_ = false;
  ++armings_;
}

void FirmwareCore::trip(Trip t, std::int64_t now_ns) {
  ++trip_counts_[static_cast<int>(t)];
  last_trip_ = t;
  last_trip_time_s_ = have_valid_ ? latest_.state.time_s : 0.0;
  if (first_trip_ == Trip::kNone) {
    first_trip_ = t;
    first_trip_time_s_ = last_trip_time_s_;
  }
  mode_ = FirmwareMode::kSafe;
  ++safe_entries_;
  if (t == Trip::kStale) {
    last_safe_entry_after_ms_ = have_valid_ ? static_cast<double>(now_ns - last_valid_ns_) * 1e-6 : 0.0;
    max_safe_entry_after_ms_ = std::max(max_safe_entry_after_ms_, last_safe_entry_after_ms_);
  }
}

MotorCommand FirmwareCore::safeCommand(bool stale) const {
  MotorCommand c{};
  if (config_.safe_action == SafeAction::kDamping && !stale)
    for (int j = 0; j < kNumPhysicalJoints; ++j) c.torque[j] = -config_.damping_Nms * latest_.state.joint_velocity[j];
  return c;
}

FirmwareCore::Output FirmwareCore::tick(const ReceivedState* fresh, std::int64_t now_ns) {
  Output out{};
  const FirmwareMode before = mode_;
  const std::int64_t cap = static_cast<std::int64_t>(config_.stale_tick_cap_ms * 1e6);
  const std::int64_t gap = last_tick_ns_ == 0 ? 0 : now_ns - last_tick_ns_;
  last_tick_ns_ = now_ns;
  if (fresh != nullptr) {
    have_valid_ = true;
    last_valid_ns_ = fresh->received_ns;
    latest_ = *fresh;
    silent_ns_ = now_ns - fresh->received_ns;
  } else if (have_valid_) {
    silent_ns_ += cap > 0 && gap > cap ? cap : gap;
  }
  const bool stale = !have_valid_ || static_cast<double>(silent_ns_) > config_.stale_ms * 1e6;
  fresh_ticks_ = stale ? 0 : std::min(fresh_ticks_ + 1, std::numeric_limits<std::int64_t>::max() - 1);
  if (arm_pending_ && !arm_standing_ && now_ns > arm_expires_ns_) {
    arm_pending_ = false;
    ++arms_expired_;
  }
  const bool armed = mode_ == FirmwareMode::kWalking || mode_ == FirmwareMode::kRampIn;
  if (armed) {
    Trip t = pending_fault_;
    if (disarm_requested_) t = Trip::kDisarm;
    if (stale) t = Trip::kStale;
    if (t != Trip::kNone) {
      out.trip = t;
      trip(t, now_ns);
    }
  } else if (arm_pending_ && fresh != nullptr && !stale) {
    // A state that would trip at once is no state to arm on: the request waits (or expires).
    Vec7<double> q, qd;
    StanceTracker probe(armingStance(fresh->state));
    probe.toModel(fresh->state, q, qd);
    if (monitor_.checkState(fresh->state, q) == Trip::kNone) {
      // Without an absolute pitch reference step 1 would walk on the IMU's raw pitch (its mounting
      // offset and all): the request waits for one (both feet down) or expires.
      if (walking_.estimator().hasPitchReference(fresh->state, probe.stance())) {
        arm(*fresh);
      } else if (!arm_refused_noted_) {
        arm_refused_noted_ = true;
        ++arms_without_pitch_reference_;
      }
    }
  }
  // Disarmed, the estimate keeps following the robot (velocities, pitch, the gyro bias and the
  // IMU offset), so an arming continues it instead of starting from rest.
  if (mode_ != FirmwareMode::kWalking && mode_ != FirmwareMode::kRampIn && fresh != nullptr)
    walking_.observe(fresh->state);
  pending_fault_ = Trip::kNone;
  disarm_requested_ = false;

  if ((mode_ == FirmwareMode::kWalking || mode_ == FirmwareMode::kRampIn) && fresh != nullptr) {
    // The ramp-in scales the torque before the supervisor sees it: its estimators predict with
    // the torque the motors really apply.
    double scale = 1.0;
    if (mode_ == FirmwareMode::kRampIn)
      scale = std::clamp((fresh->state.time_s - ramp_start_s_) / (config_.ramp_ms * 1e-3), 0.0, 1.0);
    const WalkingController::Tick t = walking_.tick(fresh->state, scale);
    const Trip tr = monitor_.checkTick(t.estimated, t, walking_.gait(t.active_index));
    out.touchdown = t.touchdown;
    if (tr != Trip::kNone) {
      out.trip = tr;
      trip(tr, now_ns);
    } else {
      if (mode_ == FirmwareMode::kRampIn && scale >= 1.0) mode_ = FirmwareMode::kWalking;
      held_ = t.command;
    }
  }
  if (mode_ == FirmwareMode::kWalking || mode_ == FirmwareMode::kRampIn) {
    out.command = held_;  // between fresh states the last command is held
  } else {
    out.command = safeCommand(stale);
    out.damping = config_.safe_action == SafeAction::kDamping && !stale;
    held_ = MotorCommand{};
  }
  out.mode = mode_;
  out.controller = walking_.active();
  out.mode_changed = mode_ != before;
  out.state_seq = latest_.seq;
  return out;
}

}  // namespace biped
