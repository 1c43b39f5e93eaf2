// The messages a tick of the core makes, built in one place for the firmware's loop and for
// tools/replay (which compares them bit for bit with a log): the motor command of every tick, the
// step decision of a tick that starts a step, and the supervisor's status.
#pragma once

#include <cstdint>

#include "commander/firmware_core.h"
#include "biped_lcm/motor_command_t.hpp"
#include "biped_lcm/step_decision_t.hpp"
#include "biped_lcm/supervisor_status_t.hpp"

namespace biped {

biped_lcm::motor_command_t commandMessage(const FirmwareCore::Output& out, std::int64_t seq, std::int64_t now_ns);

inline bool isWalking(FirmwareMode m) { return m == FirmwareMode::kWalking || m == FirmwareMode::kRampIn; }

// A step started this tick (touchdown, or the first tick after arming): it has a decision record.
inline bool startsStep(const FirmwareCore::Output& out, bool walking_before) {
  return isWalking(out.mode) && (out.touchdown || !walking_before);
}

// The supervisor's decision after a tick that starts a step; s: the newest state the tick read.
biped_lcm::step_decision_t decisionMessage(const FirmwareCore& core, std::int64_t seq, std::int64_t now_ns,
                                           const ReceivedState& s, int previous_controller);

// The supervisor's and the commander's state (SUPERVISOR_STATUS), at step events and at 10 Hz.
biped_lcm::supervisor_status_t statusMessage(const FirmwareCore& core, std::int64_t seq, std::int64_t now_ns,
                                             std::uint64_t library_hash);

}  // namespace biped
