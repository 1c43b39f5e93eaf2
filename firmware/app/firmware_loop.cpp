#include "app/firmware_loop.h"

#include <sched.h>
#include <time.h>

#include <algorithm>
#include <cerrno>

#include "biped_lcm/motor_command_t.hpp"
#include "channels.h"
#include "transport/core_messages.h"

namespace biped {

FirmwareConfig coreConfig(const LoopConfig& c) {
  FirmwareConfig f = c.firmware;
  if (c.clock == ClockMode::kTimed && f.stale_tick_cap_ms <= 0) f.stale_tick_cap_ms = 2e3 / c.rate_hz;
  return f;
}

FirmwareLoop::FirmwareLoop(const GaitParameters* library, int count, std::uint64_t library_hash,
                           const LoopConfig& config)
    : config_(config),
      library_hash_(library_hash),
      validator_(static_cast<std::int64_t>(config.firmware.stale_ms * 1e6)),
      receiver_(mailbox_, validator_),
      core_(library, count, coreConfig(config)),
      state_channel_(config.channel_prefix + channels::kState),
      command_channel_(config.channel_prefix + channels::kCommand),
      arm_channel_(config.channel_prefix + channels::kArm) {
  receiver_.configureAuth(config.operator_keys, config.auth_window, arm_channel_, state_channel_);
  receiver_.configureSpeedCommands(config.channel_prefix + channels::kWalkCommand, core_.minSpeed(), core_.maxSpeed());
}

FirmwareLoop::~FirmwareLoop() { stop(); }

bool FirmwareLoop::start(std::string& error) {
  const bool command_ok =
      threadSend() ? sender_.start(config_.lcm_url, command_channel_, error) : publisher_.open(config_.lcm_url, error);
  return command_ok && telemetry_.start(config_.lcm_url, config_.channel_prefix, error) &&
         receiver_.start(config_.lcm_url, state_channel_, arm_channel_,
                         config_.clock == ClockMode::kLockstep ? LcmStateReceiver::ReceiveOn::kCaller
                                                               : LcmStateReceiver::ReceiveOn::kOwnThread,
                         error);
}

void FirmwareLoop::stop() {
  receiver_.stop();
  telemetry_.stop();
  sender_.stop();
}

void FirmwareLoop::tickOnce(std::int64_t deadline_ns, std::int64_t now_ns) {
  const std::int64_t t_start = monotonicNs();
  const std::uint64_t v = mailbox_.readIfNewer(mailbox_version_, latest_);
  const bool fresh = v != 0;
  if (fresh) {
    // The mailbox's version advances by 2 per write: a larger jump means states nobody read.
    states_superseded_ += static_cast<std::int64_t>((v - mailbox_version_) / 2) - 1;
    ++ticks_with_new_state_;
    mailbox_version_ = v;
  }
  if (const std::int64_t a = receiver_.armRequests(); a != arms_seen_) {
    arms_seen_ = a;
    core_.requestArm(now_ns);
  }
  if (const std::int64_t d = receiver_.disarmRequests(); d != disarms_seen_) {
    disarms_seen_ = d;
    core_.requestDisarm();
  }
  if (const std::int64_t w = receiver_.speedCommands(); w != speed_commands_seen_) {
    speed_commands_seen_ = w;
    speed_seen_mps_ = receiver_.commandedSpeed();
    core_.commandSpeed(speed_seen_mps_);
  }
  if (receiver_.consecutiveReceiveErrors() >= kReceiveErrorTrip) core_.reportFault(Trip::kReceiveError);
  const int controller_before = core_.walking().active();
  const bool walking_before = isWalking(core_.mode());
  postTickInput(now_ns, fresh);
  const std::int64_t t_input = monotonicNs();
  const FirmwareCore::Output out = core_.tick(fresh ? &latest_ : nullptr, now_ns);
  const std::int64_t t_core = monotonicNs();

  const biped_lcm::motor_command_t cmd = commandMessage(out, ++command_seq_, now_ns);
  auto telemetry = [&] {
    if (startsStep(out, walking_before)) postDecision(now_ns, latest_, controller_before);
    if (out.touchdown || out.mode_changed || now_ns - last_status_ns_ >= 100000000LL) postStatus(now_ns);
    if (now_ns - last_timing_ns_ >= 100000000LL) postTiming(now_ns);
    timing_.addTick();
  };
  std::int64_t t_command, t_end;
  if (threadSend()) {
    // The sender runs when the tick ends (equal priority): the telemetry first, so that the command
    // is the tick's last act and nothing of the loop's stands between it and its send.
    telemetry();
    const std::int64_t t_telemetry = monotonicNs();
    sender_.post(cmd, deadline_ns, now_ns);
    t_end = monotonicNs();
    t_command = t_core + (t_end - t_telemetry);  // the phases keep their meaning: command, then telemetry
  } else {
    const bool sent = publisher_.publish(command_channel_.c_str(), cmd);
    t_command = monotonicNs();
    if (sent)
      ++commands_sent_;
    else
      ++publish_failures_;
    // now_ns is the wake-up in the timed loop: the same latency the sender thread reports.
    command_timing_.add(deadline_ns, now_ns, t_core, t_command);
    telemetry();
    t_end = monotonicNs();
  }
  profile_.add(TickPhase::kInput, t_input - t_start);
  profile_.add(TickPhase::kCore, t_core - t_input);
  profile_.add(TickPhase::kCommand, t_command - t_core);
  profile_.add(TickPhase::kTelemetry, t_end - t_command);
}

void FirmwareLoop::postDecision(std::int64_t now_ns, const ReceivedState& s, int previous_controller) {
  if (telemetry_.postDecision(decisionMessage(core_, ++decision_seq_, now_ns, s, previous_controller)))
    ++decisions_posted_;
  else
    ++decisions_dropped_;
}

void FirmwareLoop::postTickInput(std::int64_t now_ns, bool fresh) {
  biped_lcm::tick_input_t t{};
  t.seq = command_seq_ + 1;  // the command this tick is about to send
  t.now_ns = now_ns;
  if (fresh) {
    t.state_seq = latest_.seq;
    t.state_utime = latest_.utime;
    t.state_received_ns = latest_.received_ns;
  }
  t.states_received = receiver_.received();
  t.arm_requests = arms_seen_;
  t.disarm_requests = disarms_seen_;
  t.speed_commands = speed_commands_seen_;
  t.speed_mps = speed_seen_mps_;
  t.fault = static_cast<std::int8_t>(core_.pendingFault());
  telemetry_.postTickInput(t);
}

void FirmwareLoop::postStatus(std::int64_t now_ns) {
  last_status_ns_ = now_ns;
  telemetry_.postStatus(statusMessage(core_, ++status_seq_, now_ns, library_hash_));
}

void FirmwareLoop::postTiming(std::int64_t now_ns) {
  last_timing_ns_ = now_ns;
  biped_lcm::loop_timing_t t{};
  t.seq = ++timing_seq_;
  t.utime = now_ns / 1000;
  t.rate_hz = static_cast<std::int32_t>(config_.rate_hz);
  t.ticks = timing_.ticks();
  t.missed_deadlines = timing_.missed();
  t.overruns = timing_.overruns();
  t.wakeup_latency_us[0] = timing_.latency().min;
  t.wakeup_latency_us[1] = timing_.latency().avg();
  t.wakeup_latency_us[2] = timing_.latency().max;
  t.exec_time_us[0] = timing_.execution().min;
  t.exec_time_us[1] = timing_.execution().avg();
  t.exec_time_us[2] = timing_.execution().max;
  for (int b = 0; b < 32; ++b) {
    std::int64_t c = timing_.latencyHistogram().count(b);
    if (b == 31)
      for (int r = 32; r < Histogram::kBuckets; ++r) c += timing_.latencyHistogram().count(r);
    t.latency_histogram[b] = c;
  }
  t.valid_states = validator_.accepted();
  for (int r = 0; r < kNumDropReasons; ++r) t.drops[r] = validator_.drops(static_cast<DropReason>(r));
  t.resyncs = validator_.resyncs();
  t.safe_mode = core_.mode() == FirmwareMode::kSafe;
  t.safe_mode_entries = core_.safeModeEntries();
  for (int r = 0; r < kNumTrips; ++r) t.trips[r] = core_.trips(static_cast<Trip>(r));
  t.clock_errors = clock_errors_;
  t.receive_errors = receiver_.receiveErrors();
  t.telemetry_dropped = decisions_dropped_;
  for (int a = 0; a < kNumAuthOutcomes; ++a) {
    t.operator_commands[a] = receiver_.commands().count(static_cast<AuthOutcome>(a));
    t.state_auth[a] = receiver_.stateAuth().count(static_cast<AuthOutcome>(a));
  }
  telemetry_.postTiming(t);
}

bool FirmwareLoop::sleepUntil(std::int64_t deadline, const std::atomic<bool>& keep_running) {
  const timespec ts{static_cast<time_t>(deadline / 1000000000LL), static_cast<long>(deadline % 1000000000LL)};
  std::int64_t backoff_ns = 1000000;
  while (keep_running.load(std::memory_order_relaxed)) {
    const int rc = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    if (rc == 0) return true;
    if (rc == EINTR) continue;
    // A broken clock: count it, trip, and back off with a relative sleep instead of spinning.
    ++clock_errors_;
    core_.reportFault(Trip::kClockError);
    const timespec pause{0, static_cast<long>(backoff_ns)};
    nanosleep(&pause, nullptr);
    backoff_ns = std::min<std::int64_t>(backoff_ns * 2, 100000000);
    if (monotonicNs() >= deadline) return true;
  }
  return false;
}

void FirmwareLoop::run(const std::atomic<bool>& keep_running) {
  const std::int64_t period = static_cast<std::int64_t>(1e9 / config_.rate_hz);
  const std::int64_t start = monotonicNs();
  const std::int64_t end = config_.duration_s > 0 ? start + static_cast<std::int64_t>(config_.duration_s * 1e9) : 0;
  std::int64_t deadline = start + period;
  const std::int64_t wake_early_ns = static_cast<std::int64_t>(config_.wake_early_us * 1e3);
  while (keep_running.load(std::memory_order_relaxed) && (end == 0 || monotonicNs() < end)) {
    std::int64_t wake;
    if (config_.clock == ClockMode::kLockstep) {
      receiver_.waitForArrival(static_cast<std::int64_t>(config_.firmware.stale_ms * 1e6));
      wake = monotonicNs();
      deadline = wake;  // lockstep: the state's arrival is the tick's deadline
    } else {
      if (!sleepUntil(deadline - wake_early_ns, keep_running)) break;  // stopped: no tick, no latency sample
      wake = monotonicNs();
      // The spin holds the CPU at the loop's priority: the receive thread waits behind it as it
      // waits behind a tick (a state arriving in the margin is read by the next tick).
      while (wake < deadline) wake = monotonicNs();
      timing_.addWakeup(static_cast<double>(wake - deadline) * 1e-3);
    }
    tickOnce(deadline, wake);
    const std::int64_t done = monotonicNs();
    timing_.addExecution(static_cast<double>(done - wake) * 1e-3);
    // The tick is over: the sender (equal priority, woken by the post) runs now rather than after
    // this thread has armed its next sleep's timer, a VM exit on the command's path. Not after the
    // last tick: a loop that is stopping has no next sleep, and under ordinary scheduling a yield
    // can give the CPU away for a whole time slice.
    if (threadSend() && keep_running.load(std::memory_order_relaxed) && (end == 0 || done < end)) sched_yield();
    if (config_.clock == ClockMode::kTimed) {
      deadline += period;
      if (done > deadline) {
        // Every period skipped is a missed deadline; an overrun is a tick whose own execution
        // ran past the next deadline (a late wake-up is the machine's, not ours).
        const std::int64_t skipped = (done - deadline) / period + 1;
        timing_.addMissed(skipped);
        deadline += skipped * period;  // skip, never accumulate a backlog
        if (done - wake > period) {
          timing_.addOverrun();
          if (++consecutive_overruns_ >= config_.firmware.trips.overrun_ticks) core_.reportFault(Trip::kOverrun);
        } else {
          consecutive_overruns_ = 0;
        }
      } else {
        consecutive_overruns_ = 0;
      }
    }
  }
  postStatus(monotonicNs());
  postTiming(monotonicNs());
}

}  // namespace biped
