#include "transport/telemetry.h"

#include <chrono>

#include "channels.h"

namespace biped {

bool TelemetryPublisher::start(const std::string& url, const std::string& prefix, std::string& error) {
  if (!publisher_.open(url, error)) return false;
  kept_.reserve(kDecisionsKept);
  status_channel_ = prefix + channels::kSupervisorStatus;
  timing_channel_ = prefix + channels::kLoopTiming;
  decision_channel_ = prefix + channels::kStepDecision;
  tick_input_channel_ = prefix + channels::kTickInput;
  config_channel_ = prefix + channels::kFirmwareConfig;
  running_ = true;
  // Started before the loop asks for SCHED_FIFO: this thread keeps ordinary priority, below the
  // loop and the receive thread. It polls: 2 ms is far below the 100 ms status period.
  thread_ = std::thread([this] {
    while (running_.load(std::memory_order_relaxed)) {
      drain();
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    drain();
  });
  return true;
}

void TelemetryPublisher::stop() {
  if (!running_.exchange(false)) return;
  if (thread_.joinable()) thread_.join();
}

void TelemetryPublisher::publishConfig() {
  const std::int64_t now = monotonicNs();
  if (last_config_ns_ != 0 && now - last_config_ns_ < 1000000000LL) return;
  last_config_ns_ = now;
  ++config_.seq;
  config_.utime = now / 1000;
  (publisher_.publish(config_channel_.c_str(), config_) ? published_ : failures_).fetch_add(1, std::memory_order_relaxed);
}

void TelemetryPublisher::drain() {
  auto count = [this](bool ok) { (ok ? published_ : failures_).fetch_add(1, std::memory_order_relaxed); };
  publishConfig();
  // Tick inputs before the decisions: a replay reading the log finds a tick's inputs first.
  batch_.count = 0;
  while (tick_inputs_.pop(batch_.ticks[batch_.count])) {
    if (++batch_.count == biped_lcm::tick_inputs_t::MAX_TICKS) {
      ++batch_.seq;
      batch_.dropped = tickInputsDropped();
      count(publisher_.publish(tick_input_channel_.c_str(), batch_));
      batch_.count = 0;
    }
  }
  if (batch_.count > 0) {
    ++batch_.seq;
    batch_.dropped = tickInputsDropped();
    count(publisher_.publish(tick_input_channel_.c_str(), batch_));
  }
  biped_lcm::step_decision_t d;
  while (decisions_.pop(d)) {
    count(publisher_.publish(decision_channel_.c_str(), d));
    if (kept_.size() < kDecisionsKept) kept_.push_back(d);
    else ++not_kept_;
  }
  if (const std::uint64_t v = status_.readIfNewer(status_version_, status_copy_); v != 0) {
    status_version_ = v;
    count(publisher_.publish(status_channel_.c_str(), status_copy_));
  }
  if (const std::uint64_t v = timing_.readIfNewer(timing_version_, timing_copy_); v != 0) {
    timing_version_ = v;
    count(publisher_.publish(timing_channel_.c_str(), timing_copy_));
  }
}

}  // namespace biped
