// hzd-design: designs one gait of the library and writes its gain table (see --help).
#include <fstream>
#include <iostream>

#include "common/cli_args.h"
#include "common/write_file.h"
#include "hzd/gait_table.h"

namespace {

int usageError(const std::string& message) {
  std::cerr << "hzd-design: " << message << "\n";
  return biped::cli::kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace biped;
  cli::Args args(
      {{"payload-kg", true, "nominal payload of this controller (required)", "KG"},
       {"out", true, "gain table to write (JSON, required)", "FILE"},
       {"warm-start", true, "start from this gain table's design (e.g. the neighbouring mass)", "FILE"},
       {"repeat", true, "re-run the design recorded in this table: same start, degree, intervals and gains", "FILE"},
       {"degree", true, "Bezier degree, >= 5 (default 5)", "M"},
       {"intervals", true, "Simpson intervals along the step (default 20)", "N"},
       {"kp", true, "output PD proportional gain (default 400)", "1/S2"},
       {"kd", true, "output PD derivative gain (default 40)", "1/S"},
       {"min-speed", true, "average speed band, lower end (default 0.6)", "M/S"},
       {"max-speed", true, "average speed band, upper end (default 0.9)", "M/S"},
       {"min-normal-force", true, "stance normal force floor (default 100)", "N"},
       {"max-outer-iterations", true, "augmented Lagrangian updates at most (default 12)", "N"},
       {"max-inner-iterations", true, "Ceres iterations per update at most (default 200)", "N"},
       {"cost-tolerance", true,
        "converged when feasible and the cost changed by at most this share in an update (default 1e-7)", "F"},
       {"rotor-scale", true,
        "share of the reflected rotor inertia in the design model, in [0, 1] (default 1: the robot); "
        "below 1 only as a continuation step, written but not checked on the reference plant",
        "F"},
       {"source-revision", true, "recorded in the table (tools/make-gain-library passes git's)", "REV"},
       {"quiet", false, "no progress output", ""},
       {"help", false, "show this help", ""}});
  const char* summary =
      "Designs one HZD walking gait with Ceres: Bezier virtual constraints of the normalized phase,\n"
      "impact-invariant, periodic and exponentially stable, within the contact, clearance, torque,\n"
      "joint and speed constraints, with minimal integral |u|^2 dt per metre. Then checks the\n"
      "full-order closed loop on the reference plant and writes the gain table.\n"
      "Exit codes: 0 designed and verified (a continuation step: designed), 1 infeasible or unstable\n"
      "(table still written), 2 usage.";
  if (!args.parse(argc, argv)) return usageError(args.error());
  if (args.has("help")) {
    std::cout << args.usage("hzd-design", summary);
    return 0;
  }
  hzd::DesignSettings cfg;
  hzd::FeedbackGains gains;
  double degree = 5, intervals = 20;
  double max_outer = cfg.max_outer_iterations, max_inner = cfg.max_inner_iterations;
  if (!args.number("payload-kg", 0.0, cfg.payload_kg) || !args.number("degree", 5, degree) ||
      !args.number("intervals", 20, intervals) || !args.number("kp", gains.kp, gains.kp) ||
      !args.number("kd", gains.kd, gains.kd) || !args.number("min-speed", cfg.min_speed_mps, cfg.min_speed_mps) ||
      !args.number("max-speed", cfg.max_speed_mps, cfg.max_speed_mps) ||
      !args.number("min-normal-force", cfg.min_normal_force_N, cfg.min_normal_force_N) ||
      !args.number("rotor-scale", cfg.rotor_scale, cfg.rotor_scale) ||
      !args.number("max-outer-iterations", max_outer, max_outer) ||
      !args.number("max-inner-iterations", max_inner, max_inner) ||
      !args.number("cost-tolerance", cfg.cost_tolerance, cfg.cost_tolerance))
    return usageError(args.error());
  if (!args.has("payload-kg") && !args.has("repeat")) return usageError("--payload-kg is required");
  if (!args.has("out")) return usageError("--out is required");
  // The design takes minutes: a folder that cannot be made fails now, not after it.
  if (std::string folder_error; !makeParentFolders(args.string("out"), folder_error)) {
    std::cerr << "hzd-design: " << folder_error << "\n";
    return 1;
  }
  if (cfg.payload_kg < 0.0 || cfg.payload_kg > 2.0) return usageError("--payload-kg must be within [0, 2]");
  if (degree < 5 || degree > kMaxBezierDegree || degree != static_cast<int>(degree))
    return usageError("--degree must be an integer in [5, " + std::to_string(kMaxBezierDegree) + "]");
  if (intervals < 4 || intervals > 200 || intervals != static_cast<int>(intervals))
    return usageError("--intervals must be an integer in [4, 200]");
  if (max_outer < 1 || max_outer > 100 || max_outer != static_cast<int>(max_outer) || max_inner < 1 ||
      max_inner > 10000 || max_inner != static_cast<int>(max_inner))
    return usageError("--max-outer-iterations must be an integer in [1, 100], --max-inner-iterations in [1, 10000]");
  if (!(cfg.cost_tolerance > 0.0 && cfg.cost_tolerance < 0.01))
    return usageError("--cost-tolerance must be in (0, 0.01)");
  if (gains.kp <= 0 || gains.kd <= 0) return usageError("--kp and --kd must be positive");
  if (cfg.min_speed_mps >= cfg.max_speed_mps) return usageError("--min-speed must be below --max-speed");
  if (!(cfg.rotor_scale >= 0.0 && cfg.rotor_scale <= 1.0)) return usageError("--rotor-scale must be within [0, 1]");
  cfg.degree = static_cast<int>(degree);
  cfg.intervals = static_cast<int>(intervals);
  cfg.max_outer_iterations = static_cast<int>(max_outer);
  cfg.max_inner_iterations = static_cast<int>(max_inner);
  std::ostream* progress = args.has("quiet") ? nullptr : &std::cerr;

  std::vector<double> x0 = hzd::defaultInitialGuess(cfg.degree);
  std::string warm = "default";
  if (args.has("warm-start")) {
    hzd::GaitTable previous;
    std::string error;
    if (!hzd::readGaitTable(args.string("warm-start"), previous, error)) {
      std::cerr << "hzd-design: " << error << "\n";
      return 1;
    }
    x0 = hzd::convertDegree(previous.design_variables, previous.settings.degree, cfg.degree);
    warm = args.string("warm-start");
    warm = warm.substr(warm.find_last_of('/') + 1);
  }
  if (args.has("repeat")) {
    if (args.has("warm-start")) return usageError("give --warm-start or --repeat, not both");
    hzd::GaitTable recorded;
    std::string error;
    if (!hzd::readGaitTable(args.string("repeat"), recorded, error)) {
      std::cerr << "hzd-design: " << error << "\n";
      return 1;
    }
    if (static_cast<int>(recorded.initial_design_variables.size()) !=
        hzd::numDesignVariables(recorded.settings.degree)) {
      std::cerr << "hzd-design: " << args.string("repeat") << " records no usable initial_design_variables\n";
      return 1;
    }
    const double payload = cfg.payload_kg;
    const double rotor_scale = cfg.rotor_scale;
    cfg = recorded.settings;
    if (args.has("rotor-scale")) cfg.rotor_scale = rotor_scale;
    cfg.payload_kg = args.has("payload-kg") ? payload : recorded.gait.nominal_payload_kg;
    gains = recorded.gains;
    x0 = recorded.initial_design_variables;
    warm = recorded.warm_start;
  }
  if (progress)
    *progress << "hzd-design: payload " << cfg.payload_kg << " kg, degree " << cfg.degree << ", warm start " << warm
              << "\n";

  const hzd::DesignResult design = hzd::designGait(cfg, x0, progress);
  if (progress)
    *progress << "hzd-design: " << (design.feasible ? "feasible" : "INFEASIBLE") << " after " << design.outer_iterations
              << " updates, " << design.ceres_iterations << " LM iterations, " << design.seconds
              << " s; checking closed loop\n";
  const GaitParameters gait = hzd::makeGaitParameters(design.orbit, cfg.payload_kg, gains);
  // The reference plant is the robot (full rotors): a continuation step's gait is not checked on it.
  const bool continuation_step = cfg.rotor_scale != 1.0;
  hzd::ClosedLoopCheck check;
  if (continuation_step) {
    check.failure = "not checked: continuation step (rotor scale " + std::to_string(cfg.rotor_scale) + ")";
  } else {
    check = hzd::checkClosedLoop(gait, Eigen::Map<const hzd::PostImpactState>(gait.fixed_point), cfg.payload_kg);
  }
  hzd::GaitTable table = hzd::makeGaitTable(cfg, design, gains, check);
  table.source_revision = args.string("source-revision", "unknown");
  table.warm_start = warm;
  table.initial_design_variables = x0;

  std::ofstream out;
  std::string error;
  if (!openForWriting(out, args.string("out"), error)) {
    std::cerr << "hzd-design: " << error << "\n";
    return 1;
  }
  hzd::writeGaitTable(out, table);
  if (!finishWriting(out, args.string("out"), error)) {
    std::cerr << "hzd-design: " << error << "\n";
    return 1;
  }
  if (progress) {
    *progress << "hzd-design: step " << table.step_length_m << " m in " << table.step_duration_s << " s ("
              << table.speed_mps << " m/s), energy " << table.energy_per_step_J << " J/step, restricted multiplier "
              << table.restricted_multiplier << ", full-order spectral radius " << table.spectral_radius << " ("
              << (check.ok ? "stable" : "NOT VERIFIED: " + check.failure) << ")\n"
              << "hzd-design: wrote " << args.string("out") << "\n";
  }
  return design.feasible && (check.ok || continuation_step) ? 0 : 1;
}
