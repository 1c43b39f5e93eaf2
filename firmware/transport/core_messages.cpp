#include "transport/core_messages.h"

#include "transport/message_enums.h"

namespace biped {
namespace {

// The window's nine lowest monitoring signals, best first, -1 in unused slots (selection, no heap).
void bestNine(const WindowReport& w, double (&kg)[9], double (&monitoring)[9]) {
  bool taken[kMaxCandidates] = {};
  for (int slot = 0; slot < 9; ++slot) {
    int best = -1;
    for (int i = 0; i < w.count; ++i)
      if (!taken[i] && (best < 0 || w.monitoring[i] < w.monitoring[best])) best = i;
    kg[slot] = best >= 0 ? w.candidates_kg[best] : -1.0;
    monitoring[slot] = best >= 0 ? w.monitoring[best] : -1.0;
    if (best >= 0) taken[best] = true;
  }
}

// The speed the step walks (its gait's) and the operator's command; 0 when walking one speed.
double gaitSpeed(const FirmwareCore& core) {
  return core.takesSpeedCommands() ? core.walking().speedRegulator().gaitSpeed() : 0.0;
}
double commandedSpeed(const FirmwareCore& core) {
  return core.takesSpeedCommands() ? core.walking().commandedSpeed() : 0.0;
}

}  // namespace

biped_lcm::motor_command_t commandMessage(const FirmwareCore::Output& out, std::int64_t seq, std::int64_t now_ns) {
  biped_lcm::motor_command_t cmd{};
  cmd.seq = seq;
  cmd.utime = now_ns / 1000;
  cmd.state_seq = out.state_seq;
  for (int j = 0; j < kNumPhysicalJoints; ++j) cmd.torque[j] = out.command.torque[j];
  cmd.mode = isWalking(out.mode) ? biped_lcm::motor_command_t::MODE_WALK
             : out.damping       ? biped_lcm::motor_command_t::MODE_SAFE_DAMPING
                                 : biped_lcm::motor_command_t::MODE_ZERO_TORQUE;
  cmd.controller_index = static_cast<std::int8_t>(out.controller);
  return cmd;
}

biped_lcm::step_decision_t decisionMessage(const FirmwareCore& core, std::int64_t seq, std::int64_t now_ns,
                                           const ReceivedState& s, int previous_controller) {
  const Supervisor& sup = core.walking().supervisor();
  biped_lcm::step_decision_t d{};
  d.seq = seq;
  d.utime = now_ns / 1000;
  d.sensor_time_s = s.state.time_s;
  d.step = core.walking().stepsCompleted();
  d.mode = wire::code(sup.config().mode);
  d.window_closed = sup.windowClosed();
  const WindowReport& w = sup.lastWindow();
  d.candidate_count = static_cast<std::int16_t>(w.count);
  bestNine(w, d.candidates_kg, d.monitoring);
  d.p_hat_kg = sup.pHat();
  d.previous_controller = static_cast<std::int8_t>(previous_controller);
  d.chosen_controller = static_cast<std::int8_t>(core.walking().active());
  d.restarts = sup.restarts();
  d.gait_speed_mps = gaitSpeed(core);
  d.commanded_speed_mps = commandedSpeed(core);
  return d;
}

biped_lcm::supervisor_status_t statusMessage(const FirmwareCore& core, std::int64_t seq, std::int64_t now_ns,
                                             std::uint64_t library_hash) {
  const Supervisor& sup = core.walking().supervisor();
  biped_lcm::supervisor_status_t s{};
  s.seq = seq;
  s.utime = now_ns / 1000;
  s.step = core.walking().stepsCompleted();
  s.mode = wire::code(sup.config().mode);
  s.safe_mode = core.mode() == FirmwareMode::kSafe;
  s.window_closed = sup.windowClosed();
  s.at_edge = sup.atEdge();
  s.active_controller = static_cast<std::int8_t>(core.walking().active());
  s.next_controller = static_cast<std::int8_t>(sup.nextController());
  s.p_hat_kg = sup.pHat();
  s.restarts = sup.restarts();
  const WindowReport& w = sup.lastWindow();
  s.candidate_count = static_cast<std::int16_t>(w.count);
  bestNine(w, s.best_candidates_kg, s.best_monitoring);
  s.library_hash = static_cast<std::int64_t>(library_hash);
  s.robot_file_hash = core.config().robot ? static_cast<std::int64_t>(core.config().robot->file_hash) : 0;
  s.robot_file_mismatch = core.walking().robotMismatch();
  s.firmware_mode = wire::code(core.mode());
  s.last_trip = wire::code(core.lastTrip());
  for (int t = 0; t < kNumTrips; ++t) s.trips[t] = core.trips(static_cast<Trip>(t));
  s.armings = core.armings();
  s.gait_speed_mps = gaitSpeed(core);
  s.commanded_speed_mps = commandedSpeed(core);
  return s;
}

}  // namespace biped
