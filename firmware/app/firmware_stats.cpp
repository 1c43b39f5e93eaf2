#include "app/firmware_stats.h"

#include <cstdio>

#include "commander/robot_file.h"
#include "common/json_writer.h"
#include "gait_library.h"

namespace biped {
namespace {

using json::Writer;
constexpr auto kBlock = Writer::Layout::kBlock;

void histogramStat(Writer& w, const char* name, const LoopTiming::Stat& st, const Histogram& h, bool with_min,
                   bool with_n) {
  w.key(name).beginObject();
  if (with_min) w.field("min", st.min);
  w.field("avg", st.avg()).field("p50", h.percentile(50)).field("p99", h.percentile(99)).field("max", st.max);
  if (with_n) w.field("n", st.n);
  w.endObject();
}

void writeDecisions(Writer& w, const FirmwareLoop& loop) {
  w.key("decisions").beginArray(kBlock);
  for (const auto& d : loop.telemetry().decisions()) {
    w.beginObject()
        .field("step", d.step)
        .field("sensor_time_s", d.sensor_time_s)
        .field("window_closed", d.window_closed != 0)
        .field("candidate_count", d.candidate_count)
        .field("p_hat_kg", d.p_hat_kg)
        .field("previous_controller", +d.previous_controller)
        .field("chosen_controller", +d.chosen_controller)
        .field("restarts", d.restarts)
        .field("gait_speed_mps", d.gait_speed_mps)
        .field("commanded_speed_mps", d.commanded_speed_mps);
    w.key("candidates_kg").beginArray();
    for (double kg : d.candidates_kg) w.value(kg);
    w.endArray().key("monitoring").beginArray();
    for (double m : d.monitoring) w.value(m);
    w.endArray().endObject();
  }
  w.endArray();
}

template <typename Count>
void authCounts(Writer& w, const char* name, const Count& count) {
  w.key(name).beginObject();
  for (int a = 0; a < kNumAuthOutcomes; ++a)
    w.field(authOutcomeName(static_cast<AuthOutcome>(a)), count(static_cast<AuthOutcome>(a)));
  w.endObject();
}

}  // namespace

void writeFirmwareStats(std::ostream& out, const FirmwareLoop& loop, const LoopConfig& cfg, const char* realtime,
                        const StackWatermark& stack) {
  const LoopTiming& t = loop.timing();
  const FirmwareCore& core = loop.core();
  const TripMargins& m = core.monitor().margins();
  char hash[20];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(gains::kLibraryHash));
  Writer w(out, 10);
  w.beginObject(kBlock)
      .field("rate_hz", cfg.rate_hz)
      .field("clock", cfg.clock == ClockMode::kTimed ? "timed" : "lockstep")
      .field("library_hash", hash)
      .field("library_revision", gains::kLibrarySourceRevision);
  if (cfg.firmware.robot)
    w.field("robot_file_hash", hexHash(cfg.firmware.robot->file_hash))
        .field("robot_file_mismatch", core.walking().robotMismatch());
  w.field("realtime", realtime)
      .field("stale_ms", cfg.firmware.stale_ms)
      .field("ticks", t.ticks())
      .field("missed_deadlines", t.missed())
      .field("overruns", t.overruns())
      .field("clock_errors", loop.clockErrors())
      .field("receive_errors", loop.receiveErrors());
  histogramStat(w, "wakeup_latency_us", t.latency(), t.latencyHistogram(), true, false);
  histogramStat(w, "exec_time_us", t.execution(), t.executionHistogram(), true, false);
  w.key("exec_phases_us").beginObject();
  for (int p = 0; p < kNumTickPhases; ++p) {
    const TickPhase ph = static_cast<TickPhase>(p);
    histogramStat(w, tickPhaseName(ph), loop.profile().stat(ph), loop.profile().histogram(ph), false, false);
  }
  w.endObject().field("command_send", commandSendName(cfg.command_send)).field("wake_early_us", cfg.wake_early_us);
  // Wake-up to the end of the command's send, and the send (encode + lcm_publish), either thread.
  const CommandTiming& command = loop.commandTiming();
  histogramStat(w, "command_latency_us", command.latency, command.latency_hist, false, true);
  histogramStat(w, "command_latency_from_deadline_us", command.from_deadline, command.from_deadline_hist, false, true);
  histogramStat(w, "command_send_us", command.send, command.send_hist, false, true);
  w.field("speed_commands", loop.speedCommands())
      .field("speed_library", loop.core().takesSpeedCommands())
      .field("commanded_speed_mps", loop.core().walking().commandedSpeed());
  w.field("commands_sent", loop.commandsSent())
      .field("commands_superseded", loop.commandsSuperseded())
      .field("states_received", loop.statesReceived())
      .field("valid_states", loop.validator().accepted())
      .field("ticks_with_new_state", loop.ticksWithNewState())
      .field("ticks_without_new_state", loop.ticks() - loop.ticksWithNewState())
      .field("states_superseded", loop.statesSuperseded())
      .field("resyncs", loop.validator().resyncs())
      .field("loop_stack_high_water_bytes", stack.highWaterBytes());
  w.key("drops").beginObject();
  for (int r = 0; r < kNumDropReasons; ++r)
    w.field(dropReasonName(static_cast<DropReason>(r)), loop.validator().drops(static_cast<DropReason>(r)));
  w.endObject().key("trips").beginObject();
  for (int r = 1; r < kNumTrips; ++r) w.field(tripName(static_cast<Trip>(r)), core.trips(static_cast<Trip>(r)));
  w.endObject()
      .field("last_trip", tripName(core.lastTrip()))
      .field("first_trip", tripName(core.firstTrip()))
      .field("first_trip_sensor_time_s", core.firstTripSensorTime())
      .field("last_trip_sensor_time_s", core.lastTripSensorTime())
      .field("armings", core.armings())
      .field("arm_requests", loop.armRequests())
      .field("arms_expired", core.armsExpired())
      .field("arms_without_pitch_reference", core.armsWithoutPitchReference())
      .field("arms_ignored", core.armsIgnored());
  authCounts(w, "operator_commands", [&](AuthOutcome a) { return loop.operatorCommands().count(a); });
  w.field("states_signed", loop.stateAuth().keyCount() > 0);
  authCounts(w, "state_auth", [&](AuthOutcome a) { return loop.stateAuth().count(a); });
  w.key("trip_margins")
      .beginObject()
      .field("max_torso_pitch_rad", m.max_torso_pitch_rad)
      .field("min_hip_height_m", m.min_hip_height_m)
      .field("max_phase", m.max_phase)
      .field("max_step_time_factor", m.max_step_time_factor)
      .field("max_joint_excess_rad", m.max_joint_excess_rad)
      .field("max_joint_rate_rad_s", m.max_joint_rate_rad_s)
      .field("max_saturated_ms", m.max_saturated_ms)
      .endObject();
  w.field("safe_mode_entries", core.safeModeEntries())
      .key("safe_mode_entry_after_ms")
      .beginObject()
      .field("last", core.lastSafeEntryAfterMs())
      .field("max", core.maxSafeEntryAfterMs())
      .endObject();
  w.field("final_mode", static_cast<int>(core.mode()))
      .field("final_mode_name", firmwareModeName(core.mode()))
      .field("steps", core.walking().stepsCompleted())
      .field("p_hat_kg", core.walking().supervisor().pHat())
      .field("publish_failures", loop.publishFailures())
      .field("telemetry_published", loop.telemetry().published())
      .field("decisions_posted", loop.decisionsPosted())
      .field("decisions_dropped", loop.decisionsDropped())
      .field("decisions_not_kept", loop.telemetry().decisionsNotKept());
  writeDecisions(w, loop);
  w.endObject();
}

}  // namespace biped
