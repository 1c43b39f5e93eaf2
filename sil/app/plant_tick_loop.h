// sil-plant's tick loop. Lockstep: publish state k, wait for the command that answers k (with
// faults injected, go on with the last command after --unanswered-ms; else give up after
// --command-timeout, re-sending the waiting state every --republish-ms), integrate one tick.
// Real time: paced by CLOCK_MONOTONIC, the newest command held, zero torque once the state it
// answers is more than --command-stale-ms (default 10) of simulated time old (counted: the motor
// drivers' watchdog); a plant
// more than two periods late (a stall of its CPU) pauses simulated time instead of catching up
// (counted). Stops after the steps, the duration, a fall, or when asked.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "ode/ode_plant.h"
#include "plant_bus.h"
#include "plant_cli.h"
#include "plant_publisher.h"

namespace biped::sim {

struct TickLoopResult {
  std::int64_t ticks = 0;
  std::int64_t stale_command_ticks = 0;  // real time: ticks on zero torque, the command too old
  std::int64_t stalls = 0;               // real time: wake-ups more than kMaxCatchUpPeriods late
  std::int64_t ticks_skipped = 0;        // the periods those stalls took (simulated time paused)
  std::int64_t max_late_ns = 0;          // real time: the latest wake-up
  std::int64_t republished = 0;          // lockstep: waiting states sent again
  std::int64_t unanswered = 0;           // lockstep with faults: states never answered
  std::int64_t longest_wait_ns = 0;      // lockstep: the longest wait for a command
  bool firmware_lost = false;            // lockstep: no command within --command-timeout
  std::string lost_reason;
  double wall_s = 0.0;
};

// A wake-up later than this many periods is a stall: the plant skips instead of catching up.
inline constexpr std::int64_t kMaxCatchUpPeriods = 2;

// `controller`: the controller of the newest command (the one walking now), updated each tick.
TickLoopResult runTickLoop(const SilPlantOptions& options, OdePlant& plant, PlantBus& bus, PlantPublisher& publisher,
                           int& controller, const std::atomic<bool>& running);

}  // namespace biped::sim
