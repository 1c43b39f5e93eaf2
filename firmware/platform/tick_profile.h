// Where a tick's execution time goes, phase by phase (the loop's own counters, no profiler):
// input (mailbox read, arm and disarm requests), core (FirmwareCore::tick: trips, supervisor,
// control law), command (encode and publish the motor command) and telemetry (fill the lock-free
// slots). Fixed size; the stats JSON reports each phase's p50 / p99 / max.
#pragma once

#include <cstdint>

#include "platform/loop_timing.h"

namespace biped {

enum class TickPhase : int { kInput = 0, kCore = 1, kCommand = 2, kTelemetry = 3 };
inline constexpr int kNumTickPhases = 4;

inline const char* tickPhaseName(TickPhase p) {
  static const char* names[kNumTickPhases] = {"input", "core", "command", "telemetry"};
  return names[static_cast<int>(p)];
}

class TickProfile {
 public:
  void add(TickPhase p, std::int64_t ns) {
    const double us = static_cast<double>(ns) * 1e-3;
    stats_[static_cast<int>(p)].add(us);
    hist_[static_cast<int>(p)].add(us);
  }
  const LoopTiming::Stat& stat(TickPhase p) const { return stats_[static_cast<int>(p)]; }
  const Histogram& histogram(TickPhase p) const { return hist_[static_cast<int>(p)]; }

 private:
  LoopTiming::Stat stats_[kNumTickPhases];
  Histogram hist_[kNumTickPhases];
};

}  // namespace biped
