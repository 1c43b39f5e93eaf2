// Field-by-field, bit-for-bit comparison of the messages tools/replay checks: the first field
// whose bytes differ, with both values printed exactly (%.17g and the double's bits).
#pragma once

#include <optional>
#include <string>

#include "biped_lcm/motor_command_t.hpp"
#include "biped_lcm/step_decision_t.hpp"

namespace biped::replay {

struct FieldDiff {
  std::string field;
  std::string recorded, replayed;
};

std::optional<FieldDiff> compareCommand(const biped_lcm::motor_command_t& a,
                                        const biped_lcm::motor_command_t& b);  // recorded, replayed
std::optional<FieldDiff> compareDecision(const biped_lcm::step_decision_t& a,
                                         const biped_lcm::step_decision_t& b);  // recorded, replayed

std::string exactDouble(double v);  // "%.17g (0x<bits>)"

}  // namespace biped::replay
