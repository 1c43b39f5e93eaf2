// sil-plant's side of the bus: the LCM handle, the channels, and the inbox the callbacks fill
// (the newest valid command, and the supervisor's window of each step from SUPERVISOR_STATUS).
#pragma once

#include <lcm/lcm.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "biped_lcm/motor_command_t.hpp"

namespace biped::sim {

std::int64_t monoNs();  // CLOCK_MONOTONIC, ns

// The supervisor's window after a step, as the status message carries it (its nine lowest
// monitoring signals and their candidates, best first).
struct StepWindow {
  double p_hat_kg = -1.0;
  bool at_edge = false;
  std::vector<double> candidates_kg, monitoring;
};

struct Inbox {
  biped_lcm::motor_command_t command{};
  bool have_command = false;
  std::int64_t commands = 0, bad_commands = 0;
  std::map<int, StepWindow> window_by_step;  // 1-based step index
  int keep_steps = 0;  // record windows only for the first this many steps (0: all)

  // A command that answers state `seq`.
  bool answered(std::int64_t seq) const { return have_command && command.state_seq == seq; }
};

class PlantBus {
 public:
  PlantBus() = default;
  ~PlantBus();
  PlantBus(const PlantBus&) = delete;
  PlantBus& operator=(const PlantBus&) = delete;

  // Opens the bus and subscribes to COMMAND and SUPERVISOR_STATUS; false with a message.
  bool open(const std::string& url, const std::string& prefix, int keep_steps, std::string& error);
  // Handles what arrives within timeout_ms; > 0 if a message was handled.
  int handle(int timeout_ms) { return lcm_handle_timeout(lcm_, timeout_ms); }
  // false if LCM did not send it (counted by the caller).
  bool publishState(const std::uint8_t* data, int len);
  bool publishTruth(const std::uint8_t* data, int len);

  const Inbox& inbox() const { return inbox_; }

 private:
  lcm_t* lcm_ = nullptr;
  Inbox inbox_;
  std::string state_channel_, truth_channel_;
};

}  // namespace biped::sim
