#include "plant_tick_loop.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace biped::sim {

namespace {

// Lockstep: waits for the command answering `seq`; false if the firmware is lost.
bool waitForAnswer(const SilPlantOptions& o, std::int64_t seq, PlantBus& bus, PlantPublisher& publisher,
                   const std::atomic<bool>& running, TickLoopResult& r) {
  const bool faults_on = o.faultsOn();
  // With faults injected, a state may never be answered (lost, or dropped as invalid): after
  // --unanswered-ms the plant goes on with the last command, and counts it.
  const double wait_s = faults_on ? o.unanswered_ms * 1e-3 : o.command_timeout_s;
  const std::int64_t wait_start = monoNs(), give_up = wait_start + static_cast<std::int64_t>(wait_s * 1e9);
  const std::int64_t resend_every = static_cast<std::int64_t>(o.republish_ms * 1e6);
  std::int64_t resend_at = wait_start + resend_every;
  while (running && !bus.inbox().answered(seq) && monoNs() < give_up) {
    bus.handle(1);
    // A firmware that was restarted never saw the state we published: send it again (the same
    // bytes, same seq; a live firmware drops the copy as a repeated seq).
    if (!faults_on && monoNs() >= resend_at && publisher.resendState()) {
      ++r.republished;
      resend_at += resend_every;
    }
  }
  r.longest_wait_ns = std::max(r.longest_wait_ns, monoNs() - wait_start);
  if (bus.inbox().answered(seq)) return true;
  if (faults_on) {
    ++r.unanswered;
    return true;
  }
  r.firmware_lost = running;
  r.lost_reason = "no command for state " + std::to_string(seq) + " within " + std::to_string(o.command_timeout_s) + " s";
  return false;
}

}  // namespace

TickLoopResult runTickLoop(const SilPlantOptions& o, OdePlant& plant, PlantBus& bus, PlantPublisher& publisher,
                           int& controller, const std::atomic<bool>& running) {
  TickLoopResult r;
  const auto wall_start = std::chrono::steady_clock::now();
  const std::int64_t period_ns = static_cast<std::int64_t>(o.control_dt_s * 1e9);
  const std::int64_t stale_ticks = static_cast<std::int64_t>(std::llround(o.command_stale_ms * 1e-3 / o.control_dt_s));
  std::int64_t seq = 0, next = monoNs();
  while (running && plant.stepsCompleted() < o.steps && !plant.failure().failed &&
         (o.duration_s <= 0 || plant.time() < o.duration_s)) {
    ++seq;
    publisher.publishState(seq);
    if (!o.realtime) {
      if (!waitForAnswer(o, seq, bus, publisher, running, r)) break;
    } else {
      while (bus.handle(0) > 0) {
      }
    }
    const Inbox& in = bus.inbox();
    // Real time: the command's age in the plant's own ticks since the state it answers, so a stall
    // of the plant (no ticks, no states) does not age it and a silent firmware does.
    const std::int64_t age_ticks = seq - in.command.state_seq;
    const bool fresh = in.have_command && (!o.realtime || (age_ticks >= 0 && age_ticks <= stale_ticks));
    MotorCommand cmd{};
    if (fresh) {
      for (int j = 0; j < kNumPhysicalJoints; ++j) cmd.torque[j] = in.command.torque[j];
      controller = in.command.controller_index;
    } else if (in.have_command) {
      ++r.stale_command_ticks;  // older than --command-stale-ms: zero torque
    }
    plant.advanceHeld(cmd, o.control_dt_s);
    publisher.publishTruth(seq);
    ++r.ticks;
    if (o.realtime) {
      next += period_ns;
      const timespec ts{static_cast<time_t>(next / 1000000000LL), static_cast<long>(next % 1000000000LL)};
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
      const std::int64_t late = monoNs() - next;
      r.max_late_ns = std::max(r.max_late_ns, late);
      if (late > kMaxCatchUpPeriods * period_ns) {
        // The plant stalled (its CPU did not run it): simulated time pauses instead of racing to
        // catch up on commands the firmware could not have computed. Counted.
        ++r.stalls;
        r.ticks_skipped += late / period_ns;
        next += (late / period_ns) * period_ns;
      }
    }
  }
  publisher.publishTruth(++seq);
  for (int i = 0; i < 20; ++i) bus.handle(5);  // the last supervisor status
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace biped::sim
