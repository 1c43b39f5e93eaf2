#include "app/firmware_options.h"

#include <algorithm>

#include "channels.h"
#include "speed/speed_library.h"

namespace biped {

namespace {

bool fail(std::string& error, const std::string& message) {
  error = message;
  return false;
}

}  // namespace

std::vector<cli::OptionSpec> firmwareOptionSpecs() {
  return {
      {"lcm-url", true, std::string("LCM bus (default ") + channels::kDefaultUrl + ")", "URL"},
      {"channel-prefix", true, "prefix of every channel name (keeps runs apart)", "P"},
      {"rate-hz", true, "control rate, 500-5000 (default 1000)", "HZ"},
      {"clock", true, "timed (hard timed loop, default) or lockstep (one tick per state)", "MODE"},
      {"command-send", true,
       "who sends the motor command: thread (a sender thread at the loop's priority, fed through a lock-free "
       "slot; the timed clock's default) or loop (the loop thread; the lockstep default); docs/timing.md",
       "WHO"},
      {"wake-early-us", true,
       "timed clock: wake this long before each deadline and spin to it, so the machine's wake-up lateness "
       "stays out of the tick (0-200; default 30 on the timed clock, 0 in lockstep; docs/timing.md)",
       "US"},
      {"rt", false, "ask for SCHED_FIFO and mlockall (reports what it got)", ""},
      {"cpu", true, "pin the loop to this CPU", "N"},
      {"stale-ms", true,
       "no valid state this long trips safe mode, and after it a new consistent stream (a restarted publisher) is "
       "accepted (default 20; 500 with --clock lockstep)",
       "MS"},
      {"safe-mode", true, "damping (default: u = -2 qd while states are fresh, zero torque once stale) or zero",
       "ACTION"},
      {"arm-at-start", false, "arm on the first valid state (the SIL harness; otherwise wait for an ARM request)", ""},
      {"ramp-ms", true, "torque ramp-in after arming, sensor time (default 50; 0: none)", "MS"},
      {"key-file", true,
       "the robot's key file (firmware-keygen; mode 0600): ARM/DISARM requests and states must be signed with a key in "
       "it (default $BIPED_OPERATOR_KEY, else ~/.config/biped/operator.key; none there: every request is rejected, "
       "states are taken unsigned)",
       "FILE"},
      {"command-window-ms", true,
       "a signed command's or state's timestamp may be this far behind or ahead of the firmware's clock (default 1000)",
       "MS"},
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
      {"sensor-latency-ticks", true, "ticks from a sensor sample to the tick that uses it, when estimating (default 1)",
       "N"},
      {"touchdown-velocity", true,
       "joint velocities at a touchdown when filtering them: impact-map (default: the model's impact map of the "
       "pre-impact estimate) or filter (the filter follows the jump alone, a torque spike)",
       "HOW"},
      {"motor-damping", true,
       "with motor-side encoders: the collocated damping linear (default) or bounded (its torque at 5% of each joint's "
       "limit: no torque spike at touchdown on compliant gears, but harsh robots fall downhill; docs/estimation.md)",
       "HOW"},
      {"ground-slope", true,
       "the toe line's ground when estimating: level (default: the toe line is the horizon), auto (the slope "
       "estimated once the IMU offset is known, taken off the toe line beyond 0.5 degrees) or estimate (always; "
       "docs/estimation.md, Slopes)",
       "HOW"},
      {"estimation", true,
       "state estimate: auto (default: estimated when the state carries no joint velocities), measured (trust the "
       "IMU's pitch) or estimated (docs/estimation.md)",
       "MODE"},
      {"robot-file", true,
       "the robot file from tools/commission: this robot's IMU offset, estimate bias and (if identified) bodies "
       "(default: the nominal robot)",
       "FILE"},
      {"speed", true,
       "walk the speed x mass library (gains/speed/) from the first step at this speed (m/s, within its range) and "
       "take the operator's signed speed commands (WALK_COMMAND; default: the mass library's one speed, commands "
       "refused)",
       "M/S"},
      {"speed-regulator", true, "with --speed: the step-to-step speed regulator, on (default) or off", "ON|OFF"},
      {"controller", true, "initial library controller (default 0)", "R"},
      {"dwell-steps", true, "supervisor dwell time in steps (default 1)", "N"},
      {"duration", true, "stop after this many seconds (default: run until SIGINT/SIGTERM)", "S"},
      {"stats-json", true, "write the final statistics here", "FILE"},
      {"quiet", false, "only errors and the final statistics", ""},
      {"help", false, "show this help", ""}};
}

bool firmwareConfigFromArgs(cli::Args& args, int gait_count, LoopConfig& cfg, std::string& error) {
  cfg.lcm_url = args.string("lcm-url", channels::kDefaultUrl);
  cfg.channel_prefix = args.string("channel-prefix");
  double cpu = -1, controller = 0, dwell = 1;
  if (!args.number("rate-hz", 1000, cfg.rate_hz) || !args.number("cpu", -1, cpu) ||
      !args.number("stale-ms", args.string("clock", "timed") == "lockstep" ? kLockstepStaleMs : kTimedStaleMs,
                   cfg.firmware.stale_ms) ||
      !args.number("controller", 0, controller) || !args.number("dwell-steps", 1, dwell) ||
      !args.number("duration", 0, cfg.duration_s))
    return fail(error, args.error());
  if (cfg.rate_hz < 500 || cfg.rate_hz > 5000) return fail(error, "--rate-hz must be within [500, 5000]");
  if (cfg.firmware.stale_ms <= 0 || cfg.firmware.stale_ms > 10000)
    return fail(error, "--stale-ms must be in (0, 10000]");
  if (controller < 0 || controller >= gait_count || controller != static_cast<int>(controller))
    return fail(error, "--controller must be an integer in [0, " + std::to_string(gait_count - 1) + "]");
  if (dwell < 1 || dwell != static_cast<int>(dwell)) return fail(error, "--dwell-steps must be a positive integer");
  if (cfg.duration_s < 0) return fail(error, "--duration must be >= 0");
  TripLimits& tl = cfg.firmware.trips;
  double overruns = tl.overrun_ticks;
  if (!args.number("ramp-ms", 50, cfg.firmware.ramp_ms) ||
      !args.number("arm-valid-ms", 500, cfg.firmware.arm_valid_ms) ||
      !args.number("trip-torso-pitch", tl.max_torso_pitch_rad, tl.max_torso_pitch_rad) ||
      !args.number("trip-hip-height", tl.min_hip_height_m, tl.min_hip_height_m) ||
      !args.number("trip-phase", tl.max_phase, tl.max_phase) ||
      !args.number("trip-step-factor", tl.max_step_time_factor, tl.max_step_time_factor) ||
      !args.number("trip-joint-margin", tl.joint_range_margin_rad, tl.joint_range_margin_rad) ||
      !args.number("trip-joint-rate", tl.max_joint_rate_rad_s, tl.max_joint_rate_rad_s) ||
      !args.number("trip-saturation-ms", tl.saturation_ms, tl.saturation_ms) ||
      !args.number("trip-overruns", overruns, overruns))
    return fail(error, args.error());
  if (cfg.firmware.ramp_ms < 0 || cfg.firmware.ramp_ms > 5000) return fail(error, "--ramp-ms must be in [0, 5000]");
  if (cfg.firmware.arm_valid_ms <= 0) return fail(error, "--arm-valid-ms must be > 0");
  if (tl.max_torso_pitch_rad <= 0 || tl.max_phase <= 1 || tl.max_step_time_factor <= 1 ||
      tl.max_joint_rate_rad_s <= 0 || tl.saturation_ms <= 0)
    return fail(error,
                "trip limits: --trip-torso-pitch, --trip-joint-rate, --trip-saturation-ms > 0; --trip-phase, "
                "--trip-step-factor > 1");
  if (overruns < 1 || overruns != static_cast<int>(overruns))
    return fail(error, "--trip-overruns must be a positive integer");
  tl.overrun_ticks = static_cast<int>(overruns);
  cfg.firmware.arm_at_start = args.has("arm-at-start");
  const std::string clock = args.string("clock", "timed");
  if (clock == "lockstep")
    cfg.clock = ClockMode::kLockstep;
  else if (clock != "timed")
    return fail(error, "--clock must be timed or lockstep");
  const bool timed = cfg.clock == ClockMode::kTimed;
  const std::string command_send =
      args.string("command-send", commandSendName(timed ? LoopConfig::kTimedDefaultCommandSend : CommandSend::kLoop));
  if (command_send == "thread")
    cfg.command_send = CommandSend::kThread;
  else if (command_send != "loop")
    return fail(error, "--command-send must be loop or thread");
  if (!args.number("wake-early-us", timed ? LoopConfig::kTimedDefaultWakeEarlyUs : 0.0, cfg.wake_early_us))
    return fail(error, args.error());
  if (!(cfg.wake_early_us >= 0 && cfg.wake_early_us <= LoopConfig::kMaxWakeEarlyUs))
    return fail(error, "--wake-early-us must be in [0, 200]");
  if (cfg.wake_early_us > 0 && cfg.clock != ClockMode::kTimed)
    return fail(error, "--wake-early-us needs the timed clock");
  const std::string safe = args.string("safe-mode", "damping");
  if (safe == "zero")
    cfg.firmware.safe_action = SafeAction::kZeroTorque;
  else if (safe != "damping")
    return fail(error, "--safe-mode must be damping or zero");
  if (!parseSupervisorMode(args.string("supervisor", "bracket").c_str(), cfg.firmware.supervisor.mode) ||
      cfg.firmware.supervisor.mode == SupervisorMode::kRandom)
    return fail(error, "--supervisor must be off, binary, bracket, bank9 or bank401");
  if (!parseEstimationMode(args.string("estimation", "auto").c_str(), cfg.firmware.estimation.mode))
    return fail(error, "--estimation must be auto, measured or estimated");
  if (!parseTouchdownVelocity(args.string("touchdown-velocity", "impact-map"),
                              cfg.firmware.estimation.impact_map_velocities))
    return fail(error, "--touchdown-velocity must be impact-map or filter");
  const std::string damping = args.string("motor-damping", "linear");
  if (damping != "linear" && damping != "bounded") return fail(error, "--motor-damping must be linear or bounded");
  cfg.firmware.estimation.motor_damping_bound_fraction =
      damping == "bounded" ? EstimationSettings::kBoundedMotorDampingFraction : 0.0;
  if (!parseGroundSlope(args.string("ground-slope", groundSlopeName(GroundSlopeSettings{})).c_str(),
                        cfg.firmware.estimation.slope))
    return fail(error, "--ground-slope must be auto, estimate or level");
  double latency = cfg.firmware.estimation.sensor_latency_ticks;
  if (!args.number("sensor-latency-ticks", latency, latency) || latency < 0 || latency > 3 ||
      latency != static_cast<int>(latency))
    return fail(error, "--sensor-latency-ticks must be an integer in [0, 3]");
  cfg.firmware.estimation.sensor_latency_ticks = static_cast<int>(latency);
  if (args.has("speed")) {
    const SpeedLibrary& lib = gains::kSpeedLibrary;
    const double lo = lib.minSpeed(), hi = lib.maxSpeed();
    if (!args.number("speed", 0, cfg.firmware.initial_speed_mps)) return fail(error, args.error());
    if (!(cfg.firmware.initial_speed_mps >= lo && cfg.firmware.initial_speed_mps <= hi))
      return fail(error, "--speed must be within the speed library's range [" + std::to_string(lo) + ", " +
                             std::to_string(hi) + "] m/s");
    cfg.firmware.speed_library = &lib;
  }
  const std::string regulator = args.string("speed-regulator", "on");
  if (regulator != "on" && regulator != "off") return fail(error, "--speed-regulator must be on or off");
  if (args.has("speed-regulator") && !args.has("speed")) return fail(error, "--speed-regulator needs --speed");
  cfg.firmware.speed_regulator.enabled = regulator == "on";
  cfg.firmware.initial_controller = static_cast<int>(controller);
  cfg.firmware.supervisor.fixed_controller = cfg.firmware.initial_controller;
  cfg.firmware.supervisor.dwell_steps = static_cast<int>(dwell);
  return true;
}

biped_lcm::firmware_config_t firmwareConfigRecord(int argc, const char* const* argv, std::uint64_t library_hash) {
  biped_lcm::firmware_config_t r{};
  r.library_hash = static_cast<std::int64_t>(library_hash);
  std::size_t used = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (used + a.size() + 1 > sizeof r.args) {
      r.args_truncated = true;
      break;
    }
    for (char c : a) r.args[used++] = static_cast<std::uint8_t>(c);
    r.args[used++] = 0;
  }
  r.args_length = static_cast<std::int16_t>(used);
  return r;
}

std::vector<std::string> firmwareConfigArgs(const biped_lcm::firmware_config_t& record) {
  std::vector<std::string> out;
  std::string cur;
  const int n = std::min<int>(record.args_length, static_cast<int>(sizeof record.args));
  for (int i = 0; i < n; ++i) {
    if (record.args[i] == 0) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(static_cast<char>(record.args[i]));
    }
  }
  return out;
}

}  // namespace biped
