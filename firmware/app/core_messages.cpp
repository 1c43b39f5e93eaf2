#include "app/core_messages.h"

namespace biped {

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
  d.mode = static_cast<std::int8_t>(sup.config().mode);
  d.window_closed = sup.windowClosed();
  const WindowReport& w = sup.lastWindow();
  d.candidate_count = static_cast<std::int16_t>(w.count);
  // The nine lowest monitoring signals, best first (selection, no heap).
  bool taken[kMaxCandidates] = {};
  for (int slot = 0; slot < 9; ++slot) {
    int best = -1;
    for (int i = 0; i < w.count; ++i)
      if (!taken[i] && (best < 0 || w.monitoring[i] < w.monitoring[best])) best = i;
    d.candidates_kg[slot] = best >= 0 ? w.candidates_kg[best] : -1.0;
    d.monitoring[slot] = best >= 0 ? w.monitoring[best] : -1.0;
    if (best >= 0) taken[best] = true;
  }
  d.p_hat_kg = sup.pHat();
  d.previous_controller = static_cast<std::int8_t>(previous_controller);
  d.chosen_controller = static_cast<std::int8_t>(core.walking().active());
  d.restarts = sup.restarts();
  return d;
}

}  // namespace biped
