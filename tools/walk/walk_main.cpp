// walk: the firmware's control code against a plant, in one process (see --help).
#include <fstream>
#include <iostream>

#include "commander/robot_file.h"
#include "common/cli_args.h"
#include "common/write_file.h"
#include "gait_library.h"
#include "speed/speed_library.h"
#include "supervisor/supervisor_config.h"
#include "walk/walk_session.h"

namespace {

int usageError(const std::string& m) {
  std::cerr << "walk: " << m << "\n";
  return biped::cli::kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace biped;
  std::vector<cli::OptionSpec> specs = {
      {"plant", true, "reference (the exact hybrid model; default) or ode (the SIL rigid-body plant)", "NAME"},
      {"payload-kg", true, "true payload of the plant (default 0)", "KG"},
      {"payload-schedule", true,
       "payload changes, e.g. 0:0,10:0.3,25+0.4:0 (STEP:KG at a step's start, STEP+SECONDS:KG within it)", "SPEC"},
      {"steps", true, "steps to walk (default 30)", "N"},
      {"speed-regulator", true, "with --speed: the step-to-step speed regulator, on (default) or off", "ON|OFF"},
      {"speed", true,
       "walk the speed library's gaits (gains/speed/) at this speed, or a schedule STEP:M/S,... from step 0, "
       "e.g. 0:0.4,10:0.8 (firmware control; clamped to the library's range; default: the library's one speed)",
       "SPEC"},
      {"controller", true, "library controller index, 0 = lightest (default 0)", "R"},
      {"rate-hz", true, "firmware control rate (default 1000)", "HZ"},
      {"plant-dt", true, "plant integration step (default: the plant's own, sil/ode/README.md and sil/reference)", "S"},
      {"friction", true, "ground friction coefficient (default 0.8)", "MU"},
      {"control-mode", true, "firmware (ticks at --rate-hz) or ideal (law at every RK4 stage)", "MODE"},
      {"supervisor", true, "off (default), binary, bracket, bank9 or bank401", "MODE"},
      {"random-switching", true, "a uniformly random controller every step, seeded (no supervisor)", "SEED"},
      {"dwell-steps", true, "supervisor dwell time N_d in steps (default 1)", "N"},
      {"firmware-latency-ticks", true,
       "the firmware's own sensor-latency setting, 0-3 (default 1; the plant's is --sensor-latency-ticks)", "N"},
      {"touchdown-velocity", true,
       "joint velocities at a touchdown when filtering them: impact-map (default: the model's impact map of the "
       "pre-impact estimate) or filter (the filter follows the jump alone, a torque spike)",
       "HOW"},
      {"motor-damping", true,
       "with motor-side encoders: the collocated damping linear (default) or bounded (at 5% of each joint's torque "
       "limit; docs/estimation.md)",
       "HOW"},
      {"ground-slope", true,
       "the toe line's ground when estimating: level (default: the toe line is the horizon), auto (the slope "
       "estimated once the IMU offset is known, taken off the toe line beyond 0.5 degrees) or estimate (always; "
       "docs/estimation.md, Slopes)",
       "HOW"},
      {"estimation", true,
       "the firmware's state estimate: auto (default: estimated without joint velocities), measured or estimated",
       "MODE"},
      {"window-fraction", true, "monitoring window T_h / nominal step duration (default 0.8)", "F"},
      {"lambda", true, "estimator pole, A_p = -lambda I (default 10)", "1/S"},
      {"push-at-s", true, "push the torso horizontally from this simulated time (ODE plant; default: no push)", "S"},
      {"push-at-step", true,
       "instead: push during this 0-based step (>= 1; --payload-schedule's numbering), --push-phase into it", "K"},
      {"push-phase", true,
       "with --push-at-step: the push starts this fraction of the step before's duration in "
       "(default 0.5: mid-step)",
       "F"},
      {"push-N", true, "the push's force, N, forward (+) or backward (-) (impulse = force x duration)", "N"},
      {"push-ms", true, "the push's duration (default 100 ms)", "MS"},
      {"trace", true, "CSV time series of every active estimator's |e_p| and l_p", "FILE"},
      {"json", true, "write the per-step report here", "FILE"},
      {"quiet", false, "no per-step output", ""},
      {"help", false, "show this help", ""}};
  for (const cli::OptionSpec& spec : sim::robotProfileOptionSpecs()) specs.push_back(spec);
  specs.push_back(robotFileOptionSpec());
  cli::Args args(specs);
  const char* summary =
      "Walks the firmware's controller against a plant in one process and reports every step.\n"
      "Exit codes: 0 all steps walked, 3 fall, 2 bad arguments (a refused robot file too).";
  if (!args.parse(argc, argv)) return usageError(args.error());
  if (args.has("help")) {
    std::cout << args.usage("walk", summary);
    return 0;
  }
  walk::WalkOptions o;
  double steps = 30, controller = 0, payload = 0.0;
  if (!args.number("steps", 30, steps) || !args.number("controller", 0, controller) ||
      !args.number("rate-hz", 1000, o.rate_hz) || !args.number("plant-dt", 0.0, o.plant_dt_s) ||
      !args.number("payload-kg", 0.0, payload) || !args.number("friction", 0.8, o.friction_mu))
    return usageError(args.error());
  o.plant = args.string("plant", "reference");
  if (o.plant != "reference" && o.plant != "ode")
    return usageError("--plant must be reference or ode (got '" + o.plant + "')");
  if (steps < 1 || steps != static_cast<int>(steps)) return usageError("--steps must be a positive integer");
  if (controller < 0 || controller >= gains::kGaitCount || controller != static_cast<int>(controller))
    return usageError("--controller must be an integer in [0, " + std::to_string(gains::kGaitCount - 1) + "]");
  if (o.rate_hz < 100 || o.rate_hz > 20000) return usageError("--rate-hz must be within [100, 20000]");
  if (args.has("plant-dt") && (o.plant_dt_s <= 0 || o.plant_dt_s > 1.0 / o.rate_hz))
    return usageError("--plant-dt must be in (0, 1/rate]");
  if (o.friction_mu <= 0.0 || o.friction_mu > 5.0) return usageError("--friction must be in (0, 5]");
  const std::string mode = args.string("control-mode", "firmware");
  if (mode == "ideal")
    o.mode = walk::ControlMode::kIdeal;
  else if (mode != "firmware")
    return usageError("--control-mode must be firmware or ideal");
  if (args.has("payload-kg") && args.has("payload-schedule"))
    return usageError("give --payload-kg or --payload-schedule, not both");
  if (args.has("payload-schedule")) {
    std::string error;
    if (!plant::PayloadSchedule::parse(args.string("payload-schedule"), o.payload, error)) return usageError(error);
  } else {
    if (payload < 0.0 || payload > 5.0) return usageError("--payload-kg must be within [0, 5]");
    o.payload = plant::PayloadSchedule(payload);
  }
  const std::string sup = args.string("supervisor", "off");
  if (!parseSupervisorMode(sup.c_str(), o.supervisor.mode) || o.supervisor.mode == SupervisorMode::kRandom)
    return usageError("--supervisor must be off, binary, bracket, bank9 or bank401 (got '" + sup + "')");
  double seed = 0, dwell = 1;
  if (!args.number("random-switching", 0, seed) || !args.number("dwell-steps", 1, dwell) ||
      !args.number("window-fraction", o.supervisor.window_fraction, o.supervisor.window_fraction) ||
      !args.number("lambda", o.supervisor.lambda, o.supervisor.lambda))
    return usageError(args.error());
  if (args.has("random-switching")) {
    if (o.supervisor.mode != SupervisorMode::kOff) return usageError("--random-switching replaces the supervisor");
    if (seed < 0 || seed != static_cast<double>(static_cast<long long>(seed)))
      return usageError("--random-switching needs a non-negative integer seed");
    o.supervisor.mode = SupervisorMode::kRandom;
    o.supervisor.random_seed = static_cast<std::uint64_t>(seed);
  }
  if (dwell < 1 || dwell != static_cast<int>(dwell)) return usageError("--dwell-steps must be a positive integer");
  if (!parseEstimationMode(args.string("estimation", "auto").c_str(), o.estimation.mode))
    return usageError("--estimation must be auto, measured or estimated");
  if (!parseTouchdownVelocity(args.string("touchdown-velocity", "impact-map"), o.estimation.impact_map_velocities))
    return usageError("--touchdown-velocity must be impact-map or filter");
  const std::string damping = args.string("motor-damping", "linear");
  if (damping != "linear" && damping != "bounded") return usageError("--motor-damping must be linear or bounded");
  o.estimation.motor_damping_bound_fraction =
      damping == "bounded" ? EstimationSettings::kBoundedMotorDampingFraction : 0.0;
  if (!parseGroundSlope(args.string("ground-slope", groundSlopeName(GroundSlopeSettings{})).c_str(),
                        o.estimation.slope))
    return usageError("--ground-slope must be auto, estimate or level");
  double firmware_latency = o.estimation.sensor_latency_ticks;
  if (!args.number("firmware-latency-ticks", firmware_latency, firmware_latency) || firmware_latency < 0 ||
      firmware_latency > 3 || firmware_latency != static_cast<int>(firmware_latency))
    return usageError("--firmware-latency-ticks must be an integer in [0, 3]");
  o.estimation.sensor_latency_ticks = static_cast<int>(firmware_latency);
  o.supervisor.dwell_steps = static_cast<int>(dwell);
  if (o.supervisor.window_fraction <= 0 || o.supervisor.window_fraction > 1.5)
    return usageError("--window-fraction must be in (0, 1.5]");
  if (o.supervisor.lambda < 0) return usageError("--lambda must be >= 0");
  if (o.mode == walk::ControlMode::kIdeal && o.plant != "reference")
    return usageError("--control-mode ideal needs --plant reference");
  if (o.mode == walk::ControlMode::kIdeal && o.supervisor.mode != SupervisorMode::kOff)
    return usageError("--control-mode ideal runs one fixed controller (no supervisor)");
  if (args.has("speed")) {
    std::string speed_error;
    if (!walk::SpeedSchedule::parse(args.string("speed"), o.speed, speed_error))
      return usageError("--speed: " + speed_error);
    if (o.mode != walk::ControlMode::kFirmware) return usageError("--speed needs --control-mode firmware");
    o.speed_library = &gains::kSpeedLibrary;
  }
  const std::string regulator = args.string("speed-regulator", "on");
  if (regulator != "on" && regulator != "off") return usageError("--speed-regulator must be on or off");
  if (args.has("speed-regulator") && !args.has("speed")) return usageError("--speed-regulator needs --speed");
  o.speed_regulator.enabled = regulator == "on";
  o.steps = static_cast<int>(steps);
  o.controller = static_cast<int>(controller);
  // A push on the torso (sil/ode/disturbances.h), as sil-plant's, or at a step.
  double push_ms = 100, push_step = -1;
  if (!args.number("push-at-s", -1, o.push.push_start_s) || !args.number("push-N", 0, o.push.push_force_N) ||
      !args.number("push-ms", 100, push_ms) || !args.number("push-at-step", -1, push_step) ||
      !args.number("push-phase", 0.5, o.push_phase))
    return usageError(args.error());
  const bool push_time = args.has("push-at-s"), push_at_step = args.has("push-at-step");
  if (push_time && push_at_step) return usageError("give --push-at-s or --push-at-step, not both");
  if ((push_time || push_at_step) != args.has("push-N") ||
      ((args.has("push-ms") || args.has("push-phase")) && !(push_time || push_at_step)))
    return usageError(
        "--push-at-s or --push-at-step and --push-N go together (--push-ms, --push-phase only with them)");
  if (args.has("push-phase") && !push_at_step) return usageError("--push-phase needs --push-at-step");
  if (push_time && o.push.push_start_s < 0) return usageError("--push-at-s must be >= 0");
  if (push_at_step && (push_step < 1 || push_step != static_cast<int>(push_step) || push_step >= steps))
    return usageError("--push-at-step must be an integer in [1, --steps)");
  if (push_ms <= 0 || push_ms > 10000) return usageError("--push-ms must be in (0, 10000]");
  if (o.push_phase < 0 || o.push_phase > 2) return usageError("--push-phase must be in [0, 2]");
  if ((push_time || push_at_step) && o.plant != "ode") return usageError("a push needs --plant ode");
  o.push.push_duration_s = push_ms * 1e-3;
  o.push_at_step = push_at_step ? static_cast<int>(push_step) : -1;
  sim::RobotProfileOptions robot;
  std::string profile_error;
  if (!sim::parseRobotProfileOptions(args, robot, profile_error)) return usageError(profile_error);
  if (robot.groups != 0 && o.plant != "ode") return usageError("robot profiles other than ideal need --plant ode");
  o.robot = sim::drawRobotProfile(robot);
  RobotFileContents robot_file;
  bool have_robot_file = false;
  if (!readRobotFileOption(args, robot_file, have_robot_file, profile_error)) return usageError(profile_error);
  if (have_robot_file && o.mode == walk::ControlMode::kIdeal)
    return usageError("--robot-file needs --control-mode firmware");
  if (have_robot_file) o.robot_identity = &robot_file.identity;

  std::ofstream trace_file;
  std::string error;
  if (args.has("trace") && !openForWriting(trace_file, args.string("trace"), error)) {
    std::cerr << "walk: " << error << "\n";
    return 1;
  }
  const walk::WalkResult r =
      walk::runWalk(gains::kGaits, gains::kGaitCount, o, args.has("trace") ? &trace_file : nullptr);
  if (!args.has("quiet")) {
    for (const walk::StepReport& s : r.steps) {
      std::cout << "step " << s.k << ": controller " << s.controller_index << " (" << s.controller_payload_kg * 1000
                << " g), energy " << s.energy_J << " J, " << s.length_m << " m in " << s.duration_s << " s";
      if (s.gait_speed_mps > 0.0)
        std::cout << " (" << s.length_m / s.duration_s << " m/s, gait " << s.gait_speed_mps << " m/s)";
      if (s.p_hat_kg >= 0.0) {
        std::cout << ", p_hat " << s.p_hat_kg * 1000 << " g" << (s.at_edge ? " (at edge)" : "") << ", set {";
        if (s.estimator_set_kg.size() <= 9)
          for (std::size_t i = 0; i < s.estimator_set_kg.size(); ++i)
            std::cout << (i ? "," : "") << s.estimator_set_kg[i] * 1000;
        else
          std::cout << s.estimator_set_kg.size() << " candidates";
        std::cout << "} g";
      }
      std::cout << "\n";
    }
  }
  std::cout << "walk: " << r.steps_completed << "/" << o.steps << " steps on the " << r.plant << " plant, payload "
            << o.payload.describe() << " kg" << (r.fell ? ", FELL: " + r.fall_reason : ", no fall")
            << ", steady energy " << walk::steadyEnergyPerStep(r) << " J/step (" << r.wall_seconds << " s wall)\n";
  if (args.has("trace") && !finishWriting(trace_file, args.string("trace"), error)) {
    std::cerr << "walk: " << error << "\n";
    return 1;
  }
  if (args.has("json")) {
    std::ofstream out;
    if (!openForWriting(out, args.string("json"), error)) {
      std::cerr << "walk: " << error << "\n";
      return 1;
    }
    walk::writeWalkJson(out, o, r);
    if (!finishWriting(out, args.string("json"), error)) {
      std::cerr << "walk: " << error << "\n";
      return 1;
    }
  }
  return r.fell ? 3 : 0;
}
