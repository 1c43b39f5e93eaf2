// The firmware process's loop: a hard timed loop on absolute CLOCK_MONOTONIC deadlines (or one
// tick per received state in lockstep), reading the newest valid state from the mailbox and the
// arm requests, running FirmwareCore and publishing the command (or, with CommandSend::kThread,
// handing it to the sender thread of transport/command_sender.h). Status, timing and step decisions go
// to the telemetry thread (transport/telemetry.h), not onto the bus from here.
// After start() returns, a tick allocates nothing.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "commander/firmware_core.h"
#include "platform/loop_timing.h"
#include "platform/tick_profile.h"
#include "transport/command_sender.h"
#include "transport/lcm_io.h"
#include "transport/telemetry.h"

namespace biped {

enum class ClockMode { kTimed, kLockstep };
// Who sends the motor command: the loop thread itself (default) or a sender thread at the loop's
// priority fed through a lock-free slot (docs/timing.md compares them).
enum class CommandSend { kLoop, kThread };
inline const char* commandSendName(CommandSend c) { return c == CommandSend::kLoop ? "loop" : "thread"; }

struct LoopConfig {
  std::string lcm_url;
  std::string channel_prefix;
  double rate_hz = 1000.0;
  ClockMode clock = ClockMode::kTimed;
  double duration_s = 0.0;  // 0: until stopped
  CommandSend command_send = CommandSend::kLoop;
  // Timed clock: sleep until this long before each deadline, then spin to it (0: sleep to the
  // deadline). The machine's wake-up lateness then stays out of the tick up to this margin, at the
  // cost of the spin's CPU time (docs/timing.md, "Waking early"). At most kMaxWakeEarlyUs.
  double wake_early_us = 0.0;
  static constexpr double kMaxWakeEarlyUs = 200.0;
  // The firmware binary's defaults on the timed clock (firmware_options.cpp): the pair that meets
  // both timing comparisons of docs/timing.md; lockstep keeps the loop's own send and no spin
  // (its tick starts when the state arrives: there is no deadline to wake early for).
  static constexpr CommandSend kTimedDefaultCommandSend = CommandSend::kThread;
  static constexpr double kTimedDefaultWakeEarlyUs = 30.0;
  OperatorKeyRing operator_keys;  // ARM/DISARM, and states, must be signed with one of these (none:
                                  // every command rejected, states taken unsigned)
  AuthWindow auth_window;         // how far a signed message's timestamp may be from the firmware's clock
  FirmwareConfig firmware;
};

// The core's configuration for a loop: in the timed loop the silence a tick adds is capped at two
// periods (FirmwareConfig::stale_tick_cap_ms). tools/replay builds its core with this too.
FirmwareConfig coreConfig(const LoopConfig& c);

class FirmwareLoop {
 public:
  // Consecutive failing lcm_handle_timeout calls that trip kReceiveError.
  static constexpr int kReceiveErrorTrip = 3;

  FirmwareLoop(const GaitParameters* library, int count, std::uint64_t library_hash, const LoopConfig& config);
  ~FirmwareLoop();

  // Before start(): the options record published on FIRMWARE_CONFIG (app/firmware_options.h).
  void setConfigRecord(const biped_lcm::firmware_config_t& c) { telemetry_.setConfig(c); }
  bool start(std::string& error);                   // LCM set up, receive and telemetry threads running
  void run(const std::atomic<bool>& keep_running);  // returns at the end of duration or when asked
  void stop();

  const LoopTiming& timing() const { return timing_; }
  const TickProfile& profile() const { return profile_; }
  const InputValidator& validator() const { return validator_; }
  const FirmwareCore& core() const { return core_; }
  // Speed commands the loop took (WALK_COMMANDs accepted by the receiver), and the newest speed.
  std::int64_t speedCommands() const { return speed_commands_seen_; }
  double lastCommandedSpeed() const { return speed_seen_mps_; }
  const TelemetryPublisher& telemetry() const { return telemetry_; }
  std::int64_t publishFailures() const { return publish_failures_ + telemetry_.publishFailures() + sender_.failures(); }
  // The command from the loop's wake-up to the end of its send, and the send itself (encode and
  // lcm_publish), whichever thread sends it; final after stop().
  const CommandTiming& commandTiming() const { return threadSend() ? sender_.timing() : command_timing_; }
  const LoopTiming::Stat& commandLatency() const { return commandTiming().latency; }
  const Histogram& commandLatencyHistogram() const { return commandTiming().latency_hist; }
  std::int64_t commandsSent() const { return threadSend() ? sender_.sent() : commands_sent_; }
  // Commands overwritten in the sender's slot before it sent them (always 0 with kLoop).
  std::int64_t commandsSuperseded() const { return sender_.superseded(); }
  std::thread::native_handle_type commandThread() { return sender_.threadHandle(); }
  std::int64_t ticks() const { return timing_.ticks(); }
  std::int64_t clockErrors() const { return clock_errors_; }
  std::int64_t receiveErrors() const { return receiver_.receiveErrors(); }
  std::int64_t decisionsDropped() const { return decisions_dropped_; }
  std::int64_t decisionsPosted() const { return decisions_posted_; }
  std::int64_t armRequests() const { return receiver_.armRequests(); }
  const MessageVerifier& operatorCommands() const { return receiver_.commands(); }
  const MessageVerifier& stateAuth() const { return receiver_.stateAuth(); }
  // Counters that add up: received = valid + drops; ticks = with + without a new state;
  // valid = ticks with a new state + superseded (+ at most one still unread at the end).
  std::int64_t statesReceived() const { return receiver_.received(); }
  std::thread::native_handle_type receiveThread() { return receiver_.threadHandle(); }
  std::thread::native_handle_type telemetryThread() { return telemetry_.threadHandle(); }
  std::int64_t ticksWithNewState() const { return ticks_with_new_state_; }
  std::int64_t statesSuperseded() const { return states_superseded_; }
  // Runs one tick now (the tests drive the loop by hand).
  void tickOnce(std::int64_t deadline_ns, std::int64_t now_ns);
  // Where the test harness injects raw arm messages without a bus.
  LcmStateReceiver& receiver() { return receiver_; }

 private:
  bool threadSend() const { return config_.command_send == CommandSend::kThread; }
  void postStatus(std::int64_t now_ns);
  void postTiming(std::int64_t now_ns);
  void postDecision(std::int64_t now_ns, const ReceivedState& s, int previous_controller);
  // What the core is given this tick (TICK_INPUT, for tools/replay); before core_.tick.
  void postTickInput(std::int64_t now_ns, bool fresh);
  // Sleeps until the absolute deadline; false if stopped. Errors are counted, backed off, tripped.
  bool sleepUntil(std::int64_t deadline, const std::atomic<bool>& keep_running);

  LoopConfig config_;
  std::uint64_t library_hash_;
  StateMailbox<ReceivedState> mailbox_;
  InputValidator validator_;
  LcmStateReceiver receiver_;
  LcmPublisher publisher_;  // CommandSend::kLoop
  CommandSender sender_;    // CommandSend::kThread
  TelemetryPublisher telemetry_;
  FirmwareCore core_;
  LoopTiming timing_;
  TickProfile profile_;
  std::uint64_t mailbox_version_ = 0;
  ReceivedState latest_{};
  std::int64_t arms_seen_ = 0, disarms_seen_ = 0, speed_commands_seen_ = 0;
  double speed_seen_mps_ = 0.0;  // the newest speed command taken (recorded for replay)
  std::int64_t command_seq_ = 0, status_seq_ = 0, timing_seq_ = 0, decision_seq_ = 0;
  std::int64_t last_status_ns_ = 0, last_timing_ns_ = 0;
  std::int64_t publish_failures_ = 0, clock_errors_ = 0, commands_sent_ = 0;
  CommandTiming command_timing_;  // CommandSend::kLoop
  std::int64_t decisions_posted_ = 0, decisions_dropped_ = 0;
  int consecutive_overruns_ = 0;
  std::int64_t ticks_with_new_state_ = 0;
  std::int64_t states_superseded_ = 0;  // overwritten in the mailbox before a tick read them
  std::string state_channel_, command_channel_, arm_channel_;
};

}  // namespace biped
