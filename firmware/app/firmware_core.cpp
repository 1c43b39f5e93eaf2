#include "app/firmware_core.h"

namespace biped {

FirmwareCore::FirmwareCore(const GaitParameters* library, int count, const FirmwareConfig& config)
    : config_(config), walking_(library, count, config.supervisor, config.initial_controller) {}

void FirmwareCore::startWalking(const SensedState& s) {
  const Leg stance = (s.foot_contact[kRightLeg] && !s.foot_contact[kLeftLeg]) ? kRightLeg : kLeftLeg;
  const int controller = mode_ == FirmwareMode::kWaiting ? config_.initial_controller : walking_.active();
  walking_.restart(controller, stance);
  mode_ = FirmwareMode::kWalking;
}

MotorCommand FirmwareCore::safeCommand(const ReceivedState* fresh) const {
  MotorCommand c{};
  if (config_.safe_action == SafeAction::kDamping && fresh != nullptr)
    for (int j = 0; j < kNumPhysicalJoints; ++j) c.torque[j] = -config_.damping_Nms * fresh->state.joint_velocity[j];
  return c;
}

FirmwareCore::Output FirmwareCore::tick(const ReceivedState* fresh, std::int64_t now_ns) {
  Output out{};
  const FirmwareMode before = mode_;
  if (fresh != nullptr) {
    have_valid_ = true;
    last_valid_ns_ = fresh->received_ns;
    last_seq_ = fresh->seq;
    ++consecutive_fresh_;
  }
  const bool stale = !have_valid_ || static_cast<double>(now_ns - last_valid_ns_) > config_.stale_ms * 1e6;
  if (stale) consecutive_fresh_ = 0;

  switch (mode_) {
    case FirmwareMode::kWaiting:
      if (fresh != nullptr) startWalking(fresh->state);
      break;
    case FirmwareMode::kWalking:
      if (stale) {
        mode_ = FirmwareMode::kSafe;
        ++safe_entries_;
        last_safe_entry_after_ms_ = have_valid_ ? static_cast<double>(now_ns - last_valid_ns_) * 1e-6 : 0.0;
        if (last_safe_entry_after_ms_ > max_safe_entry_after_ms_) max_safe_entry_after_ms_ = last_safe_entry_after_ms_;
      }
      break;
    case FirmwareMode::kSafe:
      if (fresh != nullptr && consecutive_fresh_ >= config_.reentry_ticks) startWalking(fresh->state);
      break;
  }

  if (mode_ == FirmwareMode::kWalking) {
    if (fresh != nullptr) {
      const WalkingController::Tick t = walking_.tick(fresh->state);
      held_ = t.command;
      out.touchdown = t.touchdown;
    }
    out.command = held_;  // between fresh states the last command is held
  } else {
    out.command = safeCommand(fresh);
    held_ = MotorCommand{};
  }
  out.mode = mode_;
  out.controller = walking_.active();
  out.mode_changed = mode_ != before;
  out.state_seq = last_seq_;
  return out;
}

}  // namespace biped
