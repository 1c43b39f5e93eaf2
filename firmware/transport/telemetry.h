// Telemetry leaves the control loop here: the loop fills supervisor_status_t and loop_timing_t
// (plain structs, no encoding) into lock-free slots and step decisions into a ring; a thread at
// ordinary priority encodes and publishes them. The loop itself only publishes the command.
// Each tick's inputs (tick_input_t) go through a ring too and leave in batches on TICK_INPUT; the
// firmware's options go out on FIRMWARE_CONFIG at start and once a second (tools/replay needs both).
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "transport/lcm_io.h"
#include "platform/spsc_queue.h"
#include "platform/state_mailbox.h"
#include "biped_lcm/firmware_config_t.hpp"
#include "biped_lcm/loop_timing_t.hpp"
#include "biped_lcm/step_decision_t.hpp"
#include "biped_lcm/supervisor_status_t.hpp"
#include "biped_lcm/tick_inputs_t.hpp"

namespace biped {

class TelemetryPublisher {
 public:
  static constexpr std::size_t kDecisionCapacity = 64;  // steps take ~0.5 s: never full in practice
  // Tick inputs: the thread drains every 2 ms; 4096 ticks (4 s at 1 kHz) ride out any stall seen.
  static constexpr std::size_t kTickInputCapacity = 4096;

  // Before start(): the configuration record to publish (at start and once a second).
  void setConfig(const biped_lcm::firmware_config_t& c) { config_ = c; }

  ~TelemetryPublisher() { stop(); }
  bool start(const std::string& url, const std::string& prefix, std::string& error);
  // Publishes what is still in the slots and the ring, then ends the thread.
  void stop();

  // Loop side: never blocks, never allocates.
  void postStatus(const biped_lcm::supervisor_status_t& s) { status_.write(s); }
  void postTiming(const biped_lcm::loop_timing_t& t) { timing_.write(t); }
  bool postDecision(const biped_lcm::step_decision_t& d) { return decisions_.push(d); }
  void postTickInput(const biped_lcm::tick_input_t& t) {
    if (!tick_inputs_.push(t)) tick_inputs_dropped_.fetch_add(1, std::memory_order_relaxed);
  }
  std::int64_t tickInputsDropped() const { return tick_inputs_dropped_.load(std::memory_order_relaxed); }

  // Every decision published, in order (kept by the telemetry thread, for --stats-json; read it
  // after stop()). The first kDecisionsKept (about 4 hours of steps), reserved at start() so the
  // process's memory does not grow with the walk (a soak saw RSS grow in steps from this record);
  // later ones are published and counted in decisionsNotKept().
  static constexpr std::size_t kDecisionsKept = 20000;
  const std::vector<biped_lcm::step_decision_t>& decisions() const { return kept_; }
  std::int64_t decisionsNotKept() const { return not_kept_; }

  // The telemetry thread (valid after start()), for its CPU affinity.
  std::thread::native_handle_type threadHandle() { return thread_.native_handle(); }

  std::int64_t published() const { return published_.load(std::memory_order_relaxed); }
  std::int64_t publishFailures() const { return failures_.load(std::memory_order_relaxed); }

 private:
  void drain();
  void publishConfig();

  StateMailbox<biped_lcm::supervisor_status_t> status_;
  StateMailbox<biped_lcm::loop_timing_t> timing_;
  SpscQueue<biped_lcm::step_decision_t, kDecisionCapacity> decisions_;
  SpscQueue<biped_lcm::tick_input_t, kTickInputCapacity> tick_inputs_;
  std::atomic<std::int64_t> tick_inputs_dropped_{0};
  biped_lcm::tick_inputs_t batch_{};  // telemetry thread only
  biped_lcm::firmware_config_t config_{};
  std::int64_t last_config_ns_ = 0;  // telemetry thread only
  LcmPublisher publisher_;
  std::string status_channel_, timing_channel_, decision_channel_, tick_input_channel_, config_channel_;
  std::uint64_t status_version_ = 0, timing_version_ = 0;
  biped_lcm::supervisor_status_t status_copy_{};
  biped_lcm::loop_timing_t timing_copy_{};
  std::vector<biped_lcm::step_decision_t> kept_;  // telemetry thread only, reserved in start()
  std::int64_t not_kept_ = 0;                      // telemetry thread only (read after stop())
  std::atomic<bool> running_{false};
  std::atomic<std::int64_t> published_{0}, failures_{0};
  std::thread thread_;
};

}  // namespace biped
