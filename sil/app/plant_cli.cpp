#include "plant_cli.h"

#include <iostream>
#include <limits>
#include <vector>

#include "channels.h"
#include "common/cli_args.h"
#include "gait_library.h"

namespace biped::sim {

namespace {

int usageError(const std::string& m) {
  std::cerr << "sil-plant: " << m << "\n";
  return cli::kExitUsage;
}

std::vector<cli::OptionSpec> optionSpecs() {
  std::vector<cli::OptionSpec> specs = {
      {"lcm-url", true, std::string("LCM bus (default ") + channels::kDefaultUrl + ")", "URL"},
      {"channel-prefix", true, "prefix of every channel name", "P"},
      {"payload-kg", true, "fixed true payload (default 0)", "KG"},
      {"payload-schedule", true, "payload changes, e.g. 0:0,10:0.3,25+0.4:0 (STEP:KG at a step's start, STEP+SECONDS:KG within it)", "SPEC"},
      {"mode", true, "lockstep (default) or realtime", "MODE"},
      {"dt", true, "ODE time step (default: OdePlantOptions, sil/ode/README.md)", "S"},
      {"control-dt", true, "one tick (default 1e-3 s)", "S"},
      {"friction", true, "ground friction coefficient (default 0.8)", "MU"},
      {"steps", true, "stop after this many steps (default 30)", "N"},
      {"duration", true, "or after this much simulated time", "S"},
      {"controller", true, "start on this library controller's limit cycle (default 0)", "R"},
      {"command-timeout", true, "lockstep: give up when a command takes longer (default 2 s)", "S"},
      {"command-stale-ms", true, "real time: zero torque once the newest command answers a state older than this, simulated (the motor drivers' watchdog; default 10)", "MS"},
      {"angle-noise", true, "sensor noise on angles, rad (default 0)", "RAD"},
      {"rate-noise", true, "sensor noise on rates, rad/s (default 0)", "RAD/S"},
      {"quantization", true, "encoder resolution, rad (default 0)", "RAD"},
      {"latency-ticks", true, "publish the state one tick late: 0 or 1 (default 0)", "N"},
      {"imu-bias", true, "constant torso pitch bias, rad", "RAD"},
      {"imu-noise", true, "torso pitch noise, rad", "RAD"},
      {"nan-dropout", true, "per-tick probability of a 5-tick NaN dropout of one joint", "P"},
      {"glitch-tick", true, "tick of a one-tick encoder jump (left knee)", "K"},
      {"glitch-rad", true, "size of that jump, rad", "RAD"},
      {"loss", true, "probability that a state message is lost", "P"},
      {"duplicate", true, "probability that a state message is sent twice", "P"},
      {"reorder", true, "probability that a state is sent after the next one (realtime)", "P"},
      {"delay-spike-prob", true, "per-tick probability of a publication delay spike", "P"},
      {"delay-spike-ms", true, "length of a delay spike, ms", "MS"},
      {"unanswered-ms", true, "lockstep with faults: advance on the last command after this wait (default 2)", "MS"},
      {"fault-seed", true, "seed of the injected faults (default 1)", "N"},
      {"push-at-s", true, "push the torso horizontally from this simulated time (default: no push)", "S"},
      {"push-N", true, "the push's force, N, forward (+) or backward (-)", "N"},
      {"push-ms", true, "the push's duration (default 100 ms)", "MS"},
      {"hole-at-m", true, "a hole in the ground from this world x (the start toe is at 0)", "M"},
      {"hole-width-m", true, "the hole's width (default 0: no hole)", "M"},
      {"falls-only", false, "end the walk only when the robot is down (hip low, torso beyond its limit) or stalls: a scuff is a contact, stance slip is not limited (with a push or a hole, so the firmware's trips can fire)", ""},
      {"keep-steps", true, "per-step records kept for the report: the first N (default 0: all)", "N"},
      {"republish-ms", true, "lockstep: send the waiting state again this often (default 100)", "MS"},
      {"json", true, "write the walk report here (walk's format)", "FILE"},
      {"quiet", false, "no per-step output", ""},
      {"key-file", true, "sign every state with this key file's newest key (firmware-keygen; the firmware, given the same file, then takes signed states only)", "FILE"},
      {"no-truth", false, "do not publish PLANT_TRUTH (when nothing on the bus records or reads it: speed runs)", ""},
      {"help", false, "show this help", ""}};
  for (const cli::OptionSpec& o : robotProfileOptionSpecs()) specs.push_back(o);
  return specs;
}

bool isCount(double v) { return v == static_cast<double>(static_cast<int>(v)); }

// The run: mode, length, start, payload and the plant's own settings.
int parseRun(cli::Args& args, SilPlantOptions& o) {
  double steps = 30, controller = 0;
  OdePlantOptions& p = o.plant;
  if (!args.number("dt", p.dt_s, p.dt_s) || !args.number("control-dt", 1e-3, o.control_dt_s) ||
      !args.number("friction", p.friction_mu, p.friction_mu) || !args.number("steps", 30, steps) ||
      !args.number("duration", 0, o.duration_s) || !args.number("controller", 0, controller) ||
      !args.number("command-timeout", 2, o.command_timeout_s) || !args.number("unanswered-ms", 2, o.unanswered_ms) ||
      !args.number("republish-ms", 100, o.republish_ms) || !args.number("command-stale-ms", 10, o.command_stale_ms))
    return usageError(args.error());
  const std::string mode = args.string("mode", "lockstep");
  if (mode != "lockstep" && mode != "realtime") return usageError("--mode must be lockstep or realtime");
  o.realtime = mode == "realtime";
  if (p.dt_s <= 0 || p.dt_s > o.control_dt_s) return usageError("--dt must be in (0, control-dt]");
  if (o.control_dt_s < 1e-4 || o.control_dt_s > 0.01) return usageError("--control-dt must be within [1e-4, 0.01]");
  if (p.friction_mu <= 0) return usageError("--friction must be positive");
  if (steps < 1 || !isCount(steps)) return usageError("--steps must be a positive integer");
  if (o.duration_s < 0 || o.command_timeout_s <= 0) return usageError("--duration must be >= 0 and --command-timeout > 0");
  if (controller < 0 || controller >= gains::kGaitCount || !isCount(controller))
    return usageError("--controller must be an integer in [0, " + std::to_string(gains::kGaitCount - 1) + "]");
  if (o.unanswered_ms <= 0 || o.republish_ms <= 0) return usageError("--unanswered-ms and --republish-ms must be > 0");
  if (o.command_stale_ms < o.control_dt_s * 1e3 || o.command_stale_ms > 10000)
    return usageError("--command-stale-ms must be within [one tick, 10000]");
  o.steps = static_cast<int>(steps);
  o.controller = static_cast<int>(controller);

  double payload = 0;
  if (!args.number("payload-kg", 0, payload)) return usageError(args.error());
  o.payload = plant::PayloadSchedule(payload);
  if (args.has("payload-schedule")) {
    if (args.has("payload-kg")) return usageError("give --payload-kg or --payload-schedule, not both");
    std::string error;
    if (!plant::PayloadSchedule::parse(args.string("payload-schedule"), o.payload, error)) return usageError(error);
  } else if (payload < 0 || payload > 5) {
    return usageError("--payload-kg must be within [0, 5]");
  }
  return -1;
}

// Sensor and transport faults on the state path.
int parseFaults(cli::Args& args, SilPlantOptions& o) {
  SensorFaultOptions& f = o.sensor_faults;
  TransportFaultOptions& t = o.transport_faults;
  double latency = 0, glitch_tick = -1, fault_seed = 1;
  if (!args.number("angle-noise", 0, f.angle_noise_rad) || !args.number("rate-noise", 0, f.rate_noise_radps) ||
      !args.number("quantization", 0, f.quantization_rad) || !args.number("latency-ticks", 0, latency) ||
      !args.number("imu-bias", 0, f.imu_bias_rad) || !args.number("imu-noise", 0, f.imu_noise_rad) ||
      !args.number("nan-dropout", 0, f.nan_dropout_prob) || !args.number("glitch-tick", -1, glitch_tick) ||
      !args.number("glitch-rad", 0, f.glitch_rad) || !args.number("loss", 0, t.loss_prob) ||
      !args.number("duplicate", 0, t.duplicate_prob) || !args.number("reorder", 0, t.reorder_prob) ||
      !args.number("delay-spike-prob", 0, t.delay_spike_prob) || !args.number("delay-spike-ms", 0, t.delay_spike_ms) ||
      !args.number("fault-seed", 1, fault_seed))
    return usageError(args.error());
  for (double p : {f.nan_dropout_prob, t.loss_prob, t.duplicate_prob, t.reorder_prob, t.delay_spike_prob})
    if (p < 0 || p > 1) return usageError("fault probabilities must be within [0, 1]");
  if (t.delay_spike_ms < 0 || t.delay_spike_ms > 1000 || f.imu_noise_rad < 0)
    return usageError("--delay-spike-ms must be within [0, 1000], --imu-noise >= 0");
  if (f.angle_noise_rad < 0 || f.rate_noise_radps < 0 || f.quantization_rad < 0 || (latency != 0 && latency != 1))
    return usageError("noise and quantization must be >= 0, --latency-ticks 0 or 1");
  if (fault_seed < 0 || !isCount(fault_seed)) return usageError("--fault-seed must be an integer >= 0");
  f.latency_ticks = static_cast<int>(latency);
  f.glitch_tick = static_cast<std::int64_t>(glitch_tick);
  f.seed = static_cast<std::uint64_t>(fault_seed);
  t.seed = static_cast<std::uint64_t>(fault_seed) + 7919;
  return -1;
}

// A push on the torso and a hole in the ground (sil/ode/disturbances.h).
int parseDisturbances(cli::Args& args, SilPlantOptions& o) {
  PlantDisturbances& d = o.plant.disturbances;
  double push_ms = 100;
  if (!args.number("push-at-s", -1, d.push_start_s) || !args.number("push-N", 0, d.push_force_N) ||
      !args.number("push-ms", 100, push_ms) || !args.number("hole-at-m", 0, d.hole_start_m) ||
      !args.number("hole-width-m", 0, d.hole_width_m))
    return usageError(args.error());
  if (args.has("push-at-s") != args.has("push-N") || (args.has("push-ms") && !args.has("push-at-s")))
    return usageError("--push-at-s and --push-N go together (and --push-ms only with them)");
  if (args.has("push-at-s") && (d.push_start_s < 0 || push_ms <= 0))
    return usageError("--push-at-s must be >= 0 and --push-ms > 0");
  if (args.has("hole-at-m") != args.has("hole-width-m") || d.hole_width_m < 0)
    return usageError("--hole-at-m and --hole-width-m go together, the width >= 0");
  d.push_duration_s = push_ms * 1e-3;
  if (args.has("falls-only")) {
    o.plant.fail_on_scuff = false;
    o.plant.max_stance_slip_m = std::numeric_limits<double>::infinity();
  }
  return -1;
}

}  // namespace

bool SilPlantOptions::faultsOn() const {
  const TransportFaultOptions& t = transport_faults;
  const SensorFaultOptions& f = sensor_faults;
  const PlantDisturbances& d = plant.disturbances;  // a robot knocked over reads out of range
  return t.loss_prob > 0 || t.duplicate_prob > 0 || t.reorder_prob > 0 || t.delay_spike_prob > 0 ||
         f.nan_dropout_prob > 0 || f.glitch_tick >= 0 || f.imu_bias_rad != 0 || f.imu_noise_rad > 0 ||
         d.push_start_s >= 0 || d.hole_width_m > 0;
}

int parseSilPlantOptions(int argc, char** argv, SilPlantOptions& o) {
  cli::Args args(optionSpecs());
  if (!args.parse(argc, argv)) return usageError(args.error());
  if (args.has("help")) {
    std::cout << args.usage("sil-plant", "The ODE plant of the robot on LCM.\n"
                                         "Exit codes: 0 all steps walked, 3 fall, 5 firmware stopped answering, 1 set-up, 2 usage.");
    return 0;
  }
  RobotProfileOptions robot_options;
  std::string profile_error;
  if (!parseRobotProfileOptions(args, robot_options, profile_error)) return usageError(profile_error);
  o.robot = drawRobotProfile(robot_options);
  o.plant.truth_errors = o.robot.truth;  // the robot as it is (all 1 for the ideal profile)
  for (auto part : {parseRun, parseFaults, parseDisturbances})
    if (const int rc = part(args, o); rc >= 0) return rc;
  double keep_steps = 0;
  if (!args.number("keep-steps", 0, keep_steps)) return usageError(args.error());
  if (keep_steps < 0 || !isCount(keep_steps)) return usageError("--keep-steps must be an integer >= 0");
  o.keep_steps = static_cast<int>(keep_steps);
  o.plant.max_step_records = o.keep_steps;
  o.lcm_url = args.string("lcm-url", channels::kDefaultUrl);
  o.channel_prefix = args.string("channel-prefix");
  o.json_path = args.string("json");
  o.quiet = args.has("quiet");
  o.publish_truth = !args.has("no-truth");
  if (args.has("key-file")) {
    std::string error;
    if (!initCrypto() || readOperatorKeys(args.string("key-file"), o.state_keys, error) != KeyFileStatus::kOk) {
      std::cerr << "sil-plant: " << error << "\n";
      return 1;
    }
  }
  return -1;
}

}  // namespace biped::sim
