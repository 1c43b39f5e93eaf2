// firmware: the walking robot's controller and supervisor as a process (see --help).
// Exit codes: 0 clean stop (signal or --duration), 1 set-up failure, 2 usage, 4 gain library
// integrity check failed, 5 robot file refused.
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "app/firmware_loop.h"
#include "app/realtime_setup.h"
#include "app/robot_file.h"
#include "app/stack_watermark.h"
#include "channels.h"
#include "common/cli_args.h"
#include "control/gait_hash.h"
#include "gait_library.h"

namespace {

std::atomic<bool> g_running{true};
void onSignal(int) { g_running.store(false); }

int usageError(const std::string& m) {
  std::cerr << "firmware: " << m << "\n";
  return biped::cli::kExitUsage;
}

// The robot's keys (--key-file or the default path) and the signed messages' clock window. A
// missing default file is no error (the firmware then rejects every operator command and takes
// unsigned states); an unsafe or malformed file, or a missing --key-file, is (exit 1).
int loadOperatorKeys(biped::cli::Args& args, biped::LoopConfig& cfg, bool quiet) {
  using namespace biped;
  double window_ms = 1000;
  if (!args.number("command-window-ms", 1000, window_ms)) return usageError(args.error());
  if (window_ms <= 0 || window_ms > 600000) return usageError("--command-window-ms must be in (0, 600000]");
  cfg.auth_window.behind_us = cfg.auth_window.ahead_us = static_cast<std::int64_t>(window_ms * 1000);
  cfg.auth_window.not_before_us = realtimeUs();
  if (!initCrypto()) {
    std::cerr << "firmware: libsodium cannot initialise\n";
    return 1;
  }
  const std::string path = args.string("key-file", defaultOperatorKeyPath());
  std::string error;
  const KeyFileStatus st = readOperatorKeys(path, cfg.operator_keys, error);
  if (st == KeyFileStatus::kError || (st == KeyFileStatus::kMissing && args.has("key-file"))) {
    std::cerr << "firmware: " << error << "\n";
    return 1;
  }
  if (st == KeyFileStatus::kMissing && !quiet) {
    std::cerr << "firmware: no operator key file (" << path
              << "): every ARM/DISARM request will be rejected and states taken unsigned (make one with firmware-keygen)\n";
  } else if (!quiet) {
    std::cerr << "firmware: operator key file " << path << ": key id";
    for (int i = 0; i < cfg.operator_keys.count; ++i) std::cerr << (i ? ", " : " ") << cfg.operator_keys.keys[i].id;
    std::cerr << "\n";
  }
  return 0;
}

void writeDecisions(std::ostream& o, const biped::FirmwareLoop& loop) {
  const auto& ds = loop.telemetry().decisions();
  o << "[";
  for (std::size_t i = 0; i < ds.size(); ++i) {
    const auto& d = ds[i];
    o << (i ? ",\n    " : "\n    ") << "{\"step\": " << d.step << ", \"sensor_time_s\": " << d.sensor_time_s
      << ", \"window_closed\": " << (d.window_closed ? "true" : "false") << ", \"candidate_count\": " << d.candidate_count
      << ", \"p_hat_kg\": " << d.p_hat_kg << ", \"previous_controller\": " << +d.previous_controller
      << ", \"chosen_controller\": " << +d.chosen_controller << ", \"restarts\": " << d.restarts << ", \"candidates_kg\": [";
    for (int k = 0; k < 9; ++k) o << (k ? ", " : "") << d.candidates_kg[k];
    o << "], \"monitoring\": [";
    for (int k = 0; k < 9; ++k) o << (k ? ", " : "") << d.monitoring[k];
    o << "]}";
  }
  o << (ds.empty() ? "]" : "\n  ]");
}

void writeStats(std::ostream& o, const biped::FirmwareLoop& loop, const biped::LoopConfig& cfg, const char* rt,
                const biped::StackWatermark& stack) {
  using namespace biped;
  const LoopTiming& t = loop.timing();
  const FirmwareCore& core = loop.core();
  const TripMargins& m = core.monitor().margins();
  char hash[20];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(gains::kLibraryHash));
  o.precision(10);
  o << "{\n  \"rate_hz\": " << cfg.rate_hz << ",\n  \"clock\": \"" << (cfg.clock == ClockMode::kTimed ? "timed" : "lockstep")
    << "\",\n  \"library_hash\": \"" << hash << "\",\n  \"library_revision\": \""
    << gains::kLibrarySourceRevision << "\",\n";
  if (cfg.firmware.robot)
    o << "  \"robot_file_hash\": \"" << hexHash(cfg.firmware.robot->file_hash) << "\",\n  \"robot_file_mismatch\": "
      << (core.walking().robotMismatch() ? "true" : "false") << ",\n";
  o << "  \"realtime\": \"" << rt << "\",\n  \"stale_ms\": " << cfg.firmware.stale_ms << ",\n  \"ticks\": " << t.ticks()
    << ",\n  \"missed_deadlines\": " << t.missed() << ",\n  \"overruns\": " << t.overruns()
    << ",\n  \"clock_errors\": " << loop.clockErrors() << ",\n  \"receive_errors\": " << loop.receiveErrors()
    << ",\n  \"wakeup_latency_us\": {\"min\": " << t.latency().min << ", \"avg\": " << t.latency().avg()
    << ", \"p50\": " << t.latencyHistogram().percentile(50) << ", \"p99\": " << t.latencyHistogram().percentile(99)
    << ", \"max\": " << t.latency().max << "},\n  \"exec_time_us\": {\"min\": " << t.execution().min
    << ", \"avg\": " << t.execution().avg() << ", \"p50\": " << t.executionHistogram().percentile(50)
    << ", \"p99\": " << t.executionHistogram().percentile(99) << ", \"max\": " << t.execution().max
    << "},\n  \"exec_phases_us\": {";
  for (int p = 0; p < kNumTickPhases; ++p) {
    const TickPhase ph = static_cast<TickPhase>(p);
    const TickProfile& prof = loop.profile();
    o << (p ? ", " : "") << "\"" << tickPhaseName(ph) << "\": {\"avg\": " << prof.stat(ph).avg()
      << ", \"p50\": " << prof.histogram(ph).percentile(50) << ", \"p99\": " << prof.histogram(ph).percentile(99)
      << ", \"max\": " << prof.stat(ph).max << "}";
  }
  auto stat = [&o](const char* name, const LoopTiming::Stat& st, const Histogram& h) {
    o << ",\n  \"" << name << "\": {\"avg\": " << st.avg() << ", \"p50\": " << h.percentile(50) << ", \"p99\": "
      << h.percentile(99) << ", \"max\": " << st.max << ", \"n\": " << st.n << "}";
  };
  o << "},\n  \"command_send\": \"" << commandSendName(cfg.command_send) << "\"";
  // Wake-up to the end of the command's send, and the send (encode + lcm_publish), either thread.
  const CommandTiming& command = loop.commandTiming();
  stat("command_latency_us", command.latency, command.latency_hist);
  stat("command_send_us", command.send, command.send_hist);
  o << ",\n  \"commands_sent\": " << loop.commandsSent() << ",\n  \"commands_superseded\": " << loop.commandsSuperseded();
  o << ",\n  \"states_received\": " << loop.statesReceived() << ",\n  \"valid_states\": " << loop.validator().accepted()
    << ",\n  \"ticks_with_new_state\": " << loop.ticksWithNewState() << ",\n  \"ticks_without_new_state\": "
    << loop.ticks() - loop.ticksWithNewState() << ",\n  \"states_superseded\": " << loop.statesSuperseded()
    << ",\n  \"resyncs\": " << loop.validator().resyncs()
    << ",\n  \"loop_stack_high_water_bytes\": " << stack.highWaterBytes() << ",\n  \"drops\": {";
  for (int r = 0; r < kNumDropReasons; ++r)
    o << (r ? ", " : "") << "\"" << dropReasonName(static_cast<DropReason>(r)) << "\": " << loop.validator().drops(static_cast<DropReason>(r));
  o << "},\n  \"trips\": {";
  for (int r = 1; r < kNumTrips; ++r)
    o << (r > 1 ? ", " : "") << "\"" << tripName(static_cast<Trip>(r)) << "\": " << core.trips(static_cast<Trip>(r));
  o << "},\n  \"last_trip\": \"" << tripName(core.lastTrip()) << "\",\n  \"first_trip\": \"" << tripName(core.firstTrip())
    << "\",\n  \"first_trip_sensor_time_s\": " << core.firstTripSensorTime()
    << ",\n  \"last_trip_sensor_time_s\": " << core.lastTripSensorTime() << ",\n  \"armings\": " << core.armings()
    << ",\n  \"arm_requests\": " << loop.armRequests() << ",\n  \"arms_expired\": " << core.armsExpired()
    << ",\n  \"arms_ignored\": " << core.armsIgnored() << ",\n  \"operator_commands\": {";
  for (int a = 0; a < kNumAuthOutcomes; ++a)
    o << (a ? ", " : "") << "\"" << authOutcomeName(static_cast<AuthOutcome>(a)) << "\": "
      << loop.operatorCommands().count(static_cast<AuthOutcome>(a));
  o << "},\n  \"states_signed\": " << (loop.stateAuth().keyCount() > 0 ? "true" : "false") << ",\n  \"state_auth\": {";
  for (int a = 0; a < kNumAuthOutcomes; ++a)
    o << (a ? ", " : "") << "\"" << authOutcomeName(static_cast<AuthOutcome>(a)) << "\": "
      << loop.stateAuth().count(static_cast<AuthOutcome>(a));
  o << "},\n  \"trip_margins\": {\"max_torso_pitch_rad\": "
    << m.max_torso_pitch_rad << ", \"min_hip_height_m\": " << m.min_hip_height_m << ", \"max_phase\": " << m.max_phase
    << ", \"max_step_time_factor\": " << m.max_step_time_factor << ", \"max_joint_excess_rad\": " << m.max_joint_excess_rad
    << ", \"max_joint_rate_rad_s\": " << m.max_joint_rate_rad_s << ", \"max_saturated_ms\": " << m.max_saturated_ms
    << "},\n  \"safe_mode_entries\": " << core.safeModeEntries() << ",\n  \"safe_mode_entry_after_ms\": {\"last\": "
    << core.lastSafeEntryAfterMs() << ", \"max\": " << core.maxSafeEntryAfterMs() << "},\n  \"final_mode\": "
    << static_cast<int>(core.mode()) << ",\n  \"final_mode_name\": \"" << firmwareModeName(core.mode())
    << "\",\n  \"steps\": " << core.walking().stepsCompleted() << ",\n  \"p_hat_kg\": " << core.walking().supervisor().pHat()
    << ",\n  \"publish_failures\": " << loop.publishFailures() << ",\n  \"telemetry_published\": " << loop.telemetry().published()
    << ",\n  \"decisions_posted\": " << loop.decisionsPosted() << ",\n  \"decisions_dropped\": " << loop.decisionsDropped()
    << ",\n  \"decisions_not_kept\": " << loop.telemetry().decisionsNotKept() << ",\n  \"decisions\": ";
  writeDecisions(o, loop);
  o << "\n}\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace biped;
  cli::Args args({{"lcm-url", true, std::string("LCM bus (default ") + channels::kDefaultUrl + ")", "URL"},
                  {"channel-prefix", true, "prefix of every channel name (keeps runs apart)", "P"},
                  {"rate-hz", true, "control rate, 500-5000 (default 1000)", "HZ"},
                  {"clock", true, "timed (hard timed loop, default) or lockstep (one tick per state)", "MODE"},
                  {"command-send", true, "who sends the motor command: loop (the loop thread, default) or thread (a sender thread at the loop's priority, fed through a lock-free slot; docs/timing.md)", "WHO"},
                  {"rt", false, "ask for SCHED_FIFO and mlockall (reports what it got)", ""},
                  {"cpu", true, "pin the loop to this CPU", "N"},
                  {"stale-ms", true, "no valid state this long trips safe mode, and after it a new consistent stream (a restarted publisher) is accepted (default 20; 500 with --clock lockstep)", "MS"},
                  {"safe-mode", true, "damping (default: u = -2 qd while states are fresh, zero torque once stale) or zero", "ACTION"},
                  {"arm-at-start", false, "arm on the first valid state (the SIL harness; otherwise wait for an ARM request)", ""},
                  {"ramp-ms", true, "torque ramp-in after arming, sensor time (default 50; 0: none)", "MS"},
                  {"key-file", true, "the robot's key file (firmware-keygen; mode 0600): ARM/DISARM requests and states must be signed with a key in it (default $BIPED_OPERATOR_KEY, else ~/.config/biped/operator.key; none there: every request is rejected, states are taken unsigned)", "FILE"},
                  {"command-window-ms", true, "a signed command's or state's timestamp may be this far behind or ahead of the firmware's clock (default 1000)", "MS"},
                  {"arm-valid-ms", true, "an arm request not accepted within this expires (default 500)", "MS"},
                  {"trip-torso-pitch", true, "fall trip: |torso pitch| above this (default 0.7 rad)", "RAD"},
                  {"trip-hip-height", true, "fall trip: hip height above the stance toe below this (default 0.55 m)", "M"},
                  {"trip-phase", true, "missed-touchdown trip: phase s above this (default 1.5)", "S"},
                  {"trip-step-factor", true, "missed-touchdown trip: step time above this x the gait's (default 2)", "X"},
                  {"trip-joint-margin", true, "joint-position trip: this far beyond a joint limit (default 0.2 rad)", "RAD"},
                  {"trip-joint-rate", true, "joint-rate trip: |joint rate| above this (default 40 rad/s)", "RAD_S"},
                  {"trip-saturation-ms", true, "torque-saturation trip: saturated this long (default 100 ms)", "MS"},
                  {"trip-overruns", true, "overrun trip: this many consecutive loop overruns (default 5)", "N"},
                  {"supervisor", true, "off, binary, bracket (default), bank9 or bank401", "MODE"},
                  {"sensor-latency-ticks", true, "ticks from a sensor sample to the tick that uses it, when estimating (default 1)", "N"},
                  {"estimation", true, "state estimate: auto (default: estimated when the state carries no joint velocities), measured (trust the IMU's pitch) or estimated (docs/estimation.md)", "MODE"},
                  {"robot-file", true, "the robot file from tools/commission: this robot's identified model and IMU offset (default: the nominal model)", "FILE"},
                  {"controller", true, "initial library controller (default 0)", "R"},
                  {"dwell-steps", true, "supervisor dwell time in steps (default 1)", "N"},
                  {"duration", true, "stop after this many seconds (default: run until SIGINT/SIGTERM)", "S"},
                  {"stats-json", true, "write the final statistics here", "FILE"},
                  {"quiet", false, "only errors and the final statistics", ""},
                  {"help", false, "show this help", ""}});
  if (!args.parse(argc, argv)) return usageError(args.error());
  if (args.has("help")) {
    std::cout << args.usage("firmware",
                            "Runs the HZD controller library and the adaptive supervisor in a hard timed loop,\n"
                            "reading STATE and ARM and publishing COMMAND (loop thread), SUPERVISOR_STATUS,\n"
                            "LOOP_TIMING and STEP_DECISION (telemetry thread) over LCM. Walking starts only when\n"
                            "armed (--arm-at-start, or build/bin/firmware-arm); after any trip (docs/safety.md) it\n"
                            "waits in safe mode to be armed again.\n"
                            "Exit codes: 0 clean stop, 1 set-up failure, 2 usage, 4 gain library integrity failure, 5 robot file refused (another model, out of bounds, unreadable).");
    return 0;
  }
  const bool quiet = args.has("quiet");
  LoopConfig cfg;
  cfg.lcm_url = args.string("lcm-url", channels::kDefaultUrl);
  cfg.channel_prefix = args.string("channel-prefix");
  double cpu = -1, controller = 0, dwell = 1;
  if (!args.number("rate-hz", 1000, cfg.rate_hz) || !args.number("cpu", -1, cpu) ||
      !args.number("stale-ms", args.string("clock", "timed") == "lockstep" ? kLockstepStaleMs : kTimedStaleMs,
                   cfg.firmware.stale_ms) ||
      !args.number("controller", 0, controller) ||
      !args.number("dwell-steps", 1, dwell) || !args.number("duration", 0, cfg.duration_s))
    return usageError(args.error());
  if (cfg.rate_hz < 500 || cfg.rate_hz > 5000) return usageError("--rate-hz must be within [500, 5000]");
  if (cfg.firmware.stale_ms <= 0 || cfg.firmware.stale_ms > 10000) return usageError("--stale-ms must be in (0, 10000]");
  if (controller < 0 || controller >= gains::kGaitCount || controller != static_cast<int>(controller))
    return usageError("--controller must be an integer in [0, " + std::to_string(gains::kGaitCount - 1) + "]");
  if (dwell < 1 || dwell != static_cast<int>(dwell)) return usageError("--dwell-steps must be a positive integer");
  if (cfg.duration_s < 0) return usageError("--duration must be >= 0");
  TripLimits& tl = cfg.firmware.trips;
  double overruns = tl.overrun_ticks;
  if (!args.number("ramp-ms", 50, cfg.firmware.ramp_ms) || !args.number("arm-valid-ms", 500, cfg.firmware.arm_valid_ms) ||
      !args.number("trip-torso-pitch", tl.max_torso_pitch_rad, tl.max_torso_pitch_rad) ||
      !args.number("trip-hip-height", tl.min_hip_height_m, tl.min_hip_height_m) ||
      !args.number("trip-phase", tl.max_phase, tl.max_phase) ||
      !args.number("trip-step-factor", tl.max_step_time_factor, tl.max_step_time_factor) ||
      !args.number("trip-joint-margin", tl.joint_range_margin_rad, tl.joint_range_margin_rad) ||
      !args.number("trip-joint-rate", tl.max_joint_rate_rad_s, tl.max_joint_rate_rad_s) ||
      !args.number("trip-saturation-ms", tl.saturation_ms, tl.saturation_ms) ||
      !args.number("trip-overruns", overruns, overruns))
    return usageError(args.error());
  if (cfg.firmware.ramp_ms < 0 || cfg.firmware.ramp_ms > 5000) return usageError("--ramp-ms must be in [0, 5000]");
  if (cfg.firmware.arm_valid_ms <= 0) return usageError("--arm-valid-ms must be > 0");
  if (tl.max_torso_pitch_rad <= 0 || tl.max_phase <= 1 || tl.max_step_time_factor <= 1 || tl.max_joint_rate_rad_s <= 0 ||
      tl.saturation_ms <= 0)
    return usageError("trip limits: --trip-torso-pitch, --trip-joint-rate, --trip-saturation-ms > 0; --trip-phase, --trip-step-factor > 1");
  if (overruns < 1 || overruns != static_cast<int>(overruns)) return usageError("--trip-overruns must be a positive integer");
  tl.overrun_ticks = static_cast<int>(overruns);
  cfg.firmware.arm_at_start = args.has("arm-at-start");
  if (const int rc = loadOperatorKeys(args, cfg, quiet); rc != 0) return rc;
  const std::string clock = args.string("clock", "timed");
  if (clock == "lockstep") cfg.clock = ClockMode::kLockstep;
  else if (clock != "timed") return usageError("--clock must be timed or lockstep");
  const std::string command_send = args.string("command-send", "loop");
  if (command_send == "thread") cfg.command_send = CommandSend::kThread;
  else if (command_send != "loop") return usageError("--command-send must be loop or thread");
  const std::string safe = args.string("safe-mode", "damping");
  if (safe == "zero") cfg.firmware.safe_action = SafeAction::kZeroTorque;
  else if (safe != "damping") return usageError("--safe-mode must be damping or zero");
  if (!parseSupervisorMode(args.string("supervisor", "bracket").c_str(), cfg.firmware.supervisor.mode) ||
      cfg.firmware.supervisor.mode == SupervisorMode::kRandom)
    return usageError("--supervisor must be off, binary, bracket, bank9 or bank401");
  if (!parseEstimationMode(args.string("estimation", "auto").c_str(), cfg.firmware.estimation.mode))
    return usageError("--estimation must be auto, measured or estimated");
  double latency = cfg.firmware.estimation.sensor_latency_ticks;
  if (!args.number("sensor-latency-ticks", latency, latency) || latency < 0 || latency > 3 || latency != static_cast<int>(latency))
    return usageError("--sensor-latency-ticks must be an integer in [0, 3]");
  cfg.firmware.estimation.sensor_latency_ticks = static_cast<int>(latency);
  // Static: the loop keeps a pointer to the robot for its whole run.
  static RobotFileContents robot_file;
  bool have_robot_file = false;
  std::string robot_error;
  if (!readRobotFileOption(args, robot_file, have_robot_file, robot_error)) {
    std::cerr << "firmware: " << robot_error << "\n";
    return 5;
  }
  if (have_robot_file) {
    cfg.firmware.robot = &robot_file.identity;
    applyRobotIdentity(robot_file.identity, cfg.firmware.estimation);
  }
  cfg.firmware.initial_controller = static_cast<int>(controller);
  cfg.firmware.supervisor.fixed_controller = cfg.firmware.initial_controller;
  cfg.firmware.supervisor.dwell_steps = static_cast<int>(dwell);

  // Start-up: the compiled gain library must be the one the generator wrote.
  const std::uint64_t hash = gaitLibraryHash(gains::kGaits, gains::kGaitCount);
  if (hash != gains::kLibraryHash) {
    std::fprintf(stderr, "firmware: gain library integrity check FAILED (computed %016llx, header says %016llx)\n",
                 static_cast<unsigned long long>(hash), static_cast<unsigned long long>(gains::kLibraryHash));
    return 4;
  }
  if (!quiet && have_robot_file)
    std::fprintf(stderr, "firmware: robot file %s ('%s', hash %s): identified model, IMU offset %+.4f rad\n",
                 args.string("robot-file").c_str(), robot_file.name.c_str(), hexHash(robot_file.identity.file_hash).c_str(),
                 robot_file.identity.imu_offset_rad);
  if (!quiet)
    std::fprintf(stderr, "firmware: gain library %d controllers, hash %016llx (revision %s) OK\n", gains::kGaitCount,
                 static_cast<unsigned long long>(hash), gains::kLibrarySourceRevision);

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::signal(SIGPIPE, SIG_IGN);
  // Static storage: the estimator bank and buffers live in .bss, not on the stack or the heap.
  static FirmwareLoop loop(gains::kGaits, gains::kGaitCount, hash, cfg);
  std::string error;
  if (!loop.start(error)) {
    std::cerr << "firmware: " << error << "\n";
    return 1;
  }
  RealtimeReport rt = setupRealtime(args.has("rt"), static_cast<int>(cpu));
  rt.text += "; " + (loop.receiver().hasOwnThread() ? setupReceiveThread(loop.receiveThread(), args.has("rt"), static_cast<int>(cpu))
                                                    : std::string("states received on the loop thread (lockstep)"));
  rt.text += "; " + setupTelemetryThread(loop.telemetryThread(), static_cast<int>(cpu));
  if (cfg.command_send == CommandSend::kThread)
    rt.text += "; " + setupCommandThread(loop.commandThread(), args.has("rt"), static_cast<int>(cpu));
  rt.text += "; " + setupLibraryThreads(args.has("rt"), static_cast<int>(cpu));
  if (!quiet)
    std::fprintf(stderr, "firmware: %s, %s clock at %.0f Hz, supervisor %s, LCM %s, channels prefix '%s'\n",
                 rt.text.c_str(), clock.c_str(), cfg.rate_hz, supervisorModeName(cfg.firmware.supervisor.mode),
                 cfg.lcm_url.c_str(), cfg.channel_prefix.c_str());
  static StackWatermark stack;
  stack.paint();
  loop.run(g_running);
  loop.stop();

  writeStats(std::cout, loop, cfg, rt.text.c_str(), stack);
  if (args.has("stats-json")) {
    std::ofstream out(args.string("stats-json"));
    writeStats(out, loop, cfg, rt.text.c_str(), stack);
  }
  return 0;
}
