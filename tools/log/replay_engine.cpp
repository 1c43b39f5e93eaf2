#include "log/replay_engine.h"

#include <memory>

#include "biped_lcm/robot_state_t.hpp"
#include "gait_library.h"
#include "transport/core_messages.h"
#include "transport/lcm_io.h"

namespace biped::replay {

namespace {

struct TickInput {
  std::int64_t now_ns = 0;
  std::int64_t state_seq = 0;     // 0: no new state
  std::int64_t state_utime = -1;  // -1: unknown (inferred)
  std::int64_t received_ns = 0;
  std::int64_t arms = 0, disarms = 0;
  std::int64_t speed_commands = 0;  // accepted WALK_COMMANDs so far (recorded only)
  double speed_mps = 0.0;
  Trip fault = Trip::kNone;
};

// The firmware's reception, fed from the log.
class Reception {
 public:
  Reception(const RecordedRun& run, std::int64_t stale_ns)
      : states_(run.states), validator_(stale_ns), receiver_(mailbox_, validator_) {}

  // Handles the logged states up to the one the tick read; false with a message when it is not
  // in the log or the replay's validation did not accept it.
  bool deliver(const TickInput& in, ReceivedState& out, std::string& problem) {
    std::size_t target = cursor_;
    for (; target < states_.size(); ++target) {
      biped_lcm::robot_state_t m{};
      const LogEvent& e = *states_[target];
      if (m.decode(e.data.data(), 0, static_cast<int>(e.data.size())) < 0) continue;
      if (m.seq == in.state_seq && (in.state_utime < 0 || m.utime == in.state_utime)) break;
    }
    if (target == states_.size()) {
      problem = "the firmware read state seq " + std::to_string(in.state_seq) + " (utime " +
                std::to_string(in.state_utime) +
                "), which is not in the log after the states replayed so far (the recorder lost it?)";
      return false;
    }
    // States not read by a tick: their reception time from the recorder's clock, aligned on the next one read.
    const std::int64_t offset = in.received_ns - states_[target]->timestamp_us * 1000;
    for (; cursor_ <= target; ++cursor_) {
      const LogEvent& e = *states_[cursor_];
      receiver_.handle(e.data.data(), static_cast<std::uint32_t>(e.data.size()),
                       cursor_ == target ? in.received_ns : e.timestamp_us * 1000 + offset);
    }
    const std::uint64_t v = mailbox_.readIfNewer(version_, out);
    if (v == 0 || out.seq != in.state_seq) {
      problem = "the replay's validation did not accept state seq " + std::to_string(in.state_seq) +
                ", which the firmware read";
      return false;
    }
    version_ = v;
    return true;
  }

 private:
  const std::vector<const LogEvent*>& states_;
  std::size_t cursor_ = 0;
  StateMailbox<ReceivedState> mailbox_;
  InputValidator validator_;
  LcmStateReceiver receiver_;
  std::uint64_t version_ = 0;
};

// One tick's input: recorded, or inferred from its command.
class Inputs {
 public:
  Inputs(const RecordedRun& run, bool infer) : run_(run), infer_(infer) {}

  bool get(std::int64_t tick, const RecordedCommand* cmd, TickInput& in, bool& exact) {
    if (const auto it = run_.inputs.find(tick); !infer_ && it != run_.inputs.end()) {
      const biped_lcm::tick_input_t& t = it->second;
      in = TickInput{t.now_ns,          t.state_seq,      t.state_utime, t.state_received_ns,       t.arm_requests,
                     t.disarm_requests, t.speed_commands, t.speed_mps,   static_cast<Trip>(t.fault)};
      exact = true;
      last_state_seq_ = t.state_seq != 0 ? t.state_seq : last_state_seq_;
      return true;
    }
    if (cmd == nullptr) return false;
    exact = false;
    in = TickInput{};
    in.now_ns = cmd->msg.utime * 1000;
    if (cmd->msg.state_seq != 0 && cmd->msg.state_seq != last_state_seq_) {
      in.state_seq = cmd->msg.state_seq;
      in.received_ns = in.now_ns;
      last_state_seq_ = in.state_seq;
    }
    while (arm_cursor_ < run_.arms.size() && run_.arms[arm_cursor_].timestamp_us < cmd->timestamp_us) {
      ++(run_.arms[arm_cursor_].arm ? arms_ : disarms_);
      ++arm_cursor_;
    }
    in.arms = arms_;
    in.disarms = disarms_;
    return true;
  }

 private:
  const RecordedRun& run_;
  bool infer_;
  std::int64_t last_state_seq_ = 0, arms_ = 0, disarms_ = 0;
  std::size_t arm_cursor_ = 0;
};

}  // namespace

ReplayReport runReplay(const RecordedRun& run, const LoopConfig& config, bool infer_inputs,
                       const TickObserver& after_tick) {
  ReplayReport r;
  auto core = std::make_unique<FirmwareCore>(gains::kGaits, gains::kGaitCount, coreConfig(config));
  auto reception = std::make_unique<Reception>(run, static_cast<std::int64_t>(config.firmware.stale_ms * 1e6));
  Inputs inputs(run, infer_inputs);
  // The log's outputs end with its last COMMAND: ticks the recorder did not see end (a real-time
  // firmware ticks on while the harness stops the recorder) have nothing to compare.
  const std::int64_t last_tick = run.commands.back().msg.seq;
  if (!run.inputs.empty())
    r.ticks_after_last_command = std::max<std::int64_t>(0, run.inputs.rbegin()->first - last_tick);
  std::size_t cmd_index = 0, decision_index = 0;
  std::int64_t arms_seen = 0, disarms_seen = 0, speed_commands_seen = 0, decision_seq = 0;
  ReceivedState latest{};
  auto diverged = [&](std::int64_t tick, const char* message, std::int64_t seq, const FieldDiff& d) {
    const Divergence div{tick, core->walking().stepsCompleted(), latest.state.time_s, message, seq, d};
    if (!r.first) r.first = div;
    std::optional<Divergence>& of_kind = std::string(message) == "COMMAND" ? r.first_command : r.first_decision;
    if (!of_kind) of_kind = div;
  };
  for (std::int64_t tick = 1; tick <= last_tick; ++tick) {
    while (cmd_index < run.commands.size() && run.commands[cmd_index].msg.seq < tick) ++cmd_index;
    const RecordedCommand* cmd =
        cmd_index < run.commands.size() && run.commands[cmd_index].msg.seq == tick ? &run.commands[cmd_index] : nullptr;
    TickInput in;
    bool exact = false;
    if (!inputs.get(tick, cmd, in, exact)) {
      r.input_problem = "tick " + std::to_string(tick) + " has neither a TICK_INPUT record nor a COMMAND in the log";
      break;
    }
    ++(exact ? r.ticks_exact : r.ticks_inferred);
    const bool fresh = in.state_seq != 0;
    if (fresh && !reception->deliver(in, latest, r.input_problem)) {
      r.input_problem = "tick " + std::to_string(tick) + ": " + r.input_problem;
      break;
    }
    if (in.arms != arms_seen) {
      arms_seen = in.arms;
      core->requestArm(in.now_ns);
    }
    if (in.disarms != disarms_seen) {
      disarms_seen = in.disarms;
      core->requestDisarm();
    }
    if (in.speed_commands != speed_commands_seen) {
      speed_commands_seen = in.speed_commands;
      core->commandSpeed(in.speed_mps);
    }
    if (in.fault != Trip::kNone) core->reportFault(in.fault);
    const int controller_before = core->walking().active();
    const bool walking_before = isWalking(core->mode());
    const FirmwareCore::Output out = core->tick(fresh ? &latest : nullptr, in.now_ns);
    ++r.ticks;
    if (after_tick) after_tick(*core);
    const biped_lcm::motor_command_t replayed = commandMessage(out, tick, in.now_ns);
    if (cmd == nullptr) {
      ++r.commands_missing;
    } else {
      ++r.commands_compared;
      if (const auto d = compareCommand(cmd->msg, replayed)) {
        ++r.commands_differing;
        diverged(tick, "COMMAND", tick, *d);
      }
    }
    if (startsStep(out, walking_before)) {
      const biped_lcm::step_decision_t d = decisionMessage(*core, ++decision_seq, in.now_ns, latest, controller_before);
      r.replayed_decisions.push_back(d);
      if (decision_index < run.decisions.size()) {
        ++r.decisions_compared;
        if (const auto diff = compareDecision(run.decisions[decision_index], d)) {
          ++r.decisions_differing;
          diverged(tick, "STEP_DECISION", d.seq, *diff);
        }
        ++decision_index;
      } else {
        ++r.decisions_differing;
        diverged(tick, "STEP_DECISION", d.seq, FieldDiff{"(record)", "none", "step " + std::to_string(d.step)});
      }
    }
  }
  if (r.input_problem.empty() && decision_index < run.decisions.size()) {
    r.decisions_differing += static_cast<std::int64_t>(run.decisions.size() - decision_index);
    const auto& d = run.decisions[decision_index];
    diverged(last_tick, "STEP_DECISION", d.seq, FieldDiff{"(record)", "step " + std::to_string(d.step), "none"});
  }
  return r;
}

}  // namespace biped::replay
