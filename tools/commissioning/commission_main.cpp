// commission: identifies the robot the firmware walks (see --help and docs/commissioning.md).
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>

#include "commissioning/commission_from_logs.h"
#include "commissioning/commissioning.h"
#include "common/cli_args.h"

namespace {

using namespace biped;

int usageError(const std::string& m) {
  std::cerr << "commission: " << m << "\n";
  return cli::kExitUsage;
}

bool parseMasses(const std::string& text, std::vector<double>& out) {
  out.clear();
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !(v >= 0.0 && v <= params::kPayloadMax_kg)) return false;
    out.push_back(v);
  }
  return !out.empty();
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

bool writeAtomically(const std::string& path, const std::string& text, std::string& error) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return (error = "cannot write " + tmp), false;
    out << text;
    out.flush();
    if (!out) return (error = "write to " + tmp + " failed"), false;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) return (error = "cannot rename " + tmp + " to " + path), false;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<cli::OptionSpec> specs = {
      {"out", true, "the robot file to write (TOML)", "FILE"},
      {"name", true, "the robot's name in the file (default: the profile and seed)", "TEXT"},
      {"loads-kg", true, "known loads of the identification walks, one walk each, fixed controller (default 0)",
       "LIST"},
      {"calibration-kg", true,
       "known load(s) of the calibration walk(s), supervisor in the loop (default 0.2); two or more loads, e.g. "
       "0.1,0.3: the estimate's bias and its gain over the load (a robot whose bias changes with the load, e.g. "
       "the harsh profile's)",
       "KG[,KG...]"},
      {"calibration-passes", true,
       "walk the calibration loads this many times, each pass with the previous pass's fit (default 1 with one "
       "load, 2 with more: the controller in the loop is then the load's)",
       "N"},
      {"average-windows", true,
       "the supervisor decides on the mean of N settled windows' estimates (robot file; default 1), or auto: the "
       "fewest (up to 8) whose mean spreads at most 4 g, from the calibration's step-to-step spread",
       "N|auto"},
      {"supervisor", true, "the supervisor of the calibration walk: bracket (default), binary, bank9 or bank401",
       "MODE"},
      {"model", true,
       "nominal (default: the file keeps the nominal bodies; IMU and payload offsets) or identified (the fitted bodies "
       "and actuators, experimental)",
       "WHICH"},
      {"steps", true, "steps per commissioning walk (default 70)", "N"},
      {"estimation", true,
       "the firmware's state estimate in the walks, as walk's --estimation: auto (default), measured or estimated "
       "(commission with the mode the robot will walk with)",
       "MODE"},
      {"plant-dt", true, "plant integration step (default: the ODE plant's own)", "S"},
      {"log", true,
       "commission from recorded LCM logs instead of walking the simulated robot: identification walk(s) with "
       "--supervisor off and one calibration walk carrying --calibration-kg with the supervisor on (see below)",
       "FILE[,FILE...]"},
      {"channel-prefix", true, "with --log: the run's channel prefix (default none)", "P"},
      {"help", false, "show this help", ""}};
  for (const cli::OptionSpec& spec : sim::robotProfileOptionSpecs()) specs.push_back(spec);
  cli::Args args(specs);
  const char* summary =
      "Commissions a robot: walks it with known loads through the firmware's own controller and state estimate\n"
      "(raw sensors and its own commands, never the plant's truth): 70 steps unloaded on the 0 g controller, then\n"
      "70 steps carrying a known calibration load with the supervisor in the loop. Writes a robot file with the\n"
      "IMU's mounting offset and the supervisor's estimate bias on this robot (what it read above the known\n"
      "load; with two loads its bias at zero load and its gain over the load), each with its 1-sigma\n"
      "uncertainty; the inertial fit of the bodies (base parameters), torque\n"
      "constants and friction is printed, and written into the file only with --model identified\n"
      "(experimental: see docs/commissioning.md). firmware, walk, campaign, tools/sil and tools/replay load\n"
      "the file with --robot-file. Here the robot is the ODE plant with a robot profile (--robot, --robot-seed).\n"
      "\n"
      "A real robot has no seed: --log FILE,... fits from the bus. Record the two walks on the robot (or with\n"
      "tools/sil), e.g.\n"
      "  tools/sil --supervisor off --controller 0 --payload-kg 0 --steps 70 --log-dir out/ident\n"
      "  tools/sil --supervisor bracket --payload-kg 0.2 --steps 70 --log-dir out/calib\n"
      "  commission --log out/ident/run.lcmlog,out/calib/run.lcmlog --calibration-kg 0.2 --out robot.toml\n"
      "Each log is replayed through this firmware's core (tools/replay), which must reproduce it bit for bit:\n"
      "the IMU offset is the one the robot's pitch filter found; the calibration is replayed with that offset\n"
      "known, and its p_hat less the known load is the estimate bias. Only the nominal model (no inertial fit).\n"
      "Exit codes: 0 written, 1 the walks, the replays or the fit failed (nothing written), 2 bad arguments.";
  if (!args.parse(argc, argv)) return usageError(args.error());
  if (args.has("help")) {
    std::cout << args.usage("commission", summary);
    return 0;
  }
  if (!args.has("out")) return usageError("--out FILE is required");
  double steps = 70;
  commission::CommissionSettings settings;
  settings.walk.plant = "ode";
  settings.progress = true;
  if (!args.number("steps", 70, steps) || !args.number("plant-dt", 0.0, settings.walk.plant_dt_s))
    return usageError(args.error());
  if (steps < 20 || steps > 1000 || steps != static_cast<int>(steps))
    return usageError("--steps must be an integer in [20, 1000]");
  settings.steps = static_cast<int>(steps);
  if (!parseMasses(args.string("loads-kg", "0"), settings.loads_kg))
    return usageError("--loads-kg must be a comma-separated list of masses in [0, 0.4]");
  if (!parseMasses(args.string("calibration-kg", "0.2"), settings.calibration_kg))
    return usageError("--calibration-kg must be a comma-separated list of masses in [0.05, 0.35]");
  for (double kg : settings.calibration_kg)
    if (!(kg >= 0.05 && kg <= 0.35))
      return usageError("--calibration-kg must be within [0.05, 0.35] (the estimate clamps at the range's ends)");
  double passes = 0;
  if (!args.number("calibration-passes", 0, passes)) return usageError(args.error());
  if (args.has("calibration-passes") && !(passes >= 1 && passes <= 4 && passes == static_cast<int>(passes)))
    return usageError("--calibration-passes must be a whole number in [1, 4]");
  settings.calibration_passes = static_cast<int>(passes);
  const std::string average = args.string("average-windows", "1");
  if (average == "auto") {
    settings.average_windows = 0;
  } else {
    char* end = nullptr;
    const long n = std::strtol(average.c_str(), &end, 10);
    if (average.empty() || *end != '\0' || n < 1 || n > 16)
      return usageError("--average-windows must be auto or a whole number in [1, 16]");
    settings.average_windows = static_cast<int>(n);
  }
  if (args.has("log")) {
    if (args.has("robot") || args.has("robot-seed") || args.has("robot-groups") || args.has("loads-kg") ||
        args.has("model") || args.has("steps") || args.has("average-windows") || args.has("calibration-passes") ||
        args.has("estimation"))
      return usageError(
          "--log fits from the logs: --robot, --robot-seed, --robot-groups, --loads-kg, --model, --steps, "
          "--average-windows, --calibration-passes and --estimation belong to the simulated walks");
    if (settings.calibration_kg.size() != 1)
      return usageError("--log: one calibration load (a gain over the load is fitted from simulated walks only)");
    commission::LogCommissionSettings ls;
    ls.logs = splitList(args.string("log"));
    ls.channel_prefix = args.string("channel-prefix");
    ls.calibration_kg = settings.calibration_kg.front();
    ls.progress = true;
    if (ls.logs.empty()) return usageError("--log needs at least one file");
    commission::LogCommissionResult lr;
    std::string error;
    if (!commission::commissionFromLogs(ls, lr, error)) {
      std::cerr << "commission: " << error << "; nothing written\n";
      return 1;
    }
    lr.contents.name = args.has("name") ? args.string("name") : "commissioned from " + ls.logs.back();
    const std::string text = formatRobotFile(lr.contents);
    if (!checkPhysicalBounds(lr.contents, error) || !writeAtomically(args.string("out"), text, error)) {
      std::cerr << "commission: " << error << "; nothing written\n";
      return 1;
    }
    const RobotIdentity& id = lr.contents.identity;
    std::printf("commission: wrote %s (hash %s) from %d identification log(s) and 1 calibration log\n",
                args.string("out").c_str(), hexHash(fnv1a(text)).c_str(), lr.identification_logs);
    std::printf("  payload estimate bias %+.2f g (sigma %.2f g) from %zu calibration estimates\n",
                id.payload_bias_kg * 1e3, id.payload_bias_sigma_kg * 1e3, lr.calibration_errors_kg.size());
    std::printf("  IMU mounting offset %+.5f rad (sigma %.5f)%s\n", id.imu_offset_rad, id.imu_offset_sigma_rad,
                id.imu_offset_known ? "" : " (not estimated: the firmware read the pitch from the IMU as exact)");
    std::printf("  %.1f s walked in the logs\n", lr.walked_s);
    return 0;
  }
  if (!parseEstimationMode(args.string("estimation", "auto").c_str(), settings.walk.estimation.mode))
    return usageError("--estimation must be auto, measured or estimated");
  settings.walk.supervisor.mode = SupervisorMode::kBracket;
  if (!parseSupervisorMode(args.string("supervisor", "bracket").c_str(), settings.walk.supervisor.mode) ||
      settings.walk.supervisor.mode == SupervisorMode::kOff || settings.walk.supervisor.mode == SupervisorMode::kRandom)
    return usageError("--supervisor must be bracket, binary, bank9 or bank401");
  const std::string model = args.string("model", "nominal");
  if (model != "identified" && model != "nominal") return usageError("--model must be identified or nominal");
  settings.identified_model = model == "identified";
  sim::RobotProfileOptions robot;
  std::string error;
  if (!sim::parseRobotProfileOptions(args, robot, error)) return usageError(error);
  settings.walk.robot = sim::drawRobotProfile(robot);

  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  commission::CommissionResult result;
  if (!commission::commissionRobot(settings, result, error)) {
    std::cerr << "commission: " << error << "; nothing written\n";
    return 1;
  }
  commission::FitReport& fit = result.fit;
  fit.contents.name = args.has("name") ? args.string("name")
                                       : "sil " + robot.profile + " (" + sim::groupNames(robot.groups) + ") seed " +
                                             std::to_string(robot.seed);
  const char* parts[] = {"torso", "left femur", "left tibia", "right femur", "right tibia", "upper arm", "forearm"};
  for (int b = 0; b < 7; ++b)
    std::printf(
        "  %-11s m %.3f (nominal %.3f, sigma %.3f) kg, m d %+.4f (%+.4f, %.4f) kg m, J %.4f (%.4f, %.4f) kg m^2\n",
        parts[b], fit.bodies[3 * b], fit.bodies_nominal[3 * b], fit.bodies_sigma[3 * b], fit.bodies[3 * b + 1],
        fit.bodies_nominal[3 * b + 1], fit.bodies_sigma[3 * b + 1], fit.bodies[3 * b + 2],
        fit.bodies_nominal[3 * b + 2], fit.bodies_sigma[3 * b + 2]);
  if (!checkPhysicalBounds(fit.contents, error)) {
    std::cerr << "commission: torque residual per coordinate, nominal -> identified (N m rms):";
    for (std::size_t i = 0; i < fit.residual_rms_per_coord.size(); ++i)
      std::cerr << " " << fit.nominal_rms_per_coord[i] << "->" << fit.residual_rms_per_coord[i];
    std::cerr << "\n";
    std::cerr << "commission: the identified robot is outside physical bounds (" << error << "); nothing written\n";
    return 1;
  }
  const std::string text = formatRobotFile(fit.contents);
  if (!writeAtomically(args.string("out"), text, error)) {
    std::cerr << "commission: " << error << "\n";
    return 1;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const RobotFileContents& c = fit.contents;
  std::printf("commission: wrote %s (hash %s): %d samples, torque residual %.3f N m rms\n", args.string("out").c_str(),
              hexHash(fnv1a(text)).c_str(), c.samples, c.residual_rms_Nm);
  std::printf("  torque residual per coordinate, nominal model -> identified (N m rms):");
  for (std::size_t i = 0; i < fit.residual_rms_per_coord.size(); ++i)
    std::printf(" %.3f->%.3f", fit.nominal_rms_per_coord[i], fit.residual_rms_per_coord[i]);
  std::printf("\n");
  for (const commission::CommissionResult::Calibration& k : result.calibrations)
    std::printf("  calibration at %.0f g: the estimate read %+.2f g above it (sigma %.2f g, steps spread %.2f g)\n",
                k.load_kg * 1e3, k.mean_error_kg * 1e3, k.sigma_kg * 1e3, k.spread_kg * 1e3);
  if (result.calibrations.size() > 1)
    std::printf("  payload estimate bias %+.2f g at zero load (sigma %.2f g), gain %.4f (sigma %.4f)\n",
                c.identity.payload_bias_kg * 1e3, c.identity.payload_bias_sigma_kg * 1e3, c.identity.payload_gain,
                c.identity.payload_gain_sigma);
  else
    std::printf("  payload estimate bias %+.2f g (sigma %.2f g) from %zu calibration estimates\n",
                c.identity.payload_bias_kg * 1e3, c.identity.payload_bias_sigma_kg * 1e3,
                result.calibration_errors_kg.size());
  if (c.identity.estimate_average_windows != 1)
    std::printf("  supervisor decides on the mean of %d settled windows\n", c.identity.estimate_average_windows);
  std::printf("  IMU mounting offset %+.5f rad (sigma %.5f)%s\n", c.identity.imu_offset_rad,
              c.identity.imu_offset_sigma_rad,
              c.identity.imu_offset_known ? "" : " (not estimated: the IMU gives the pitch exactly)");
  std::printf("  torque constant scale");
  for (double v : c.torque_constant_scale) std::printf(" %.3f", v);
  std::printf("\n  friction scale       ");
  for (double v : c.friction_scale) std::printf(" %.3f", v);
  std::printf("\n  %.1f s walked, %.1f s CPU, %.1f s wall\n", result.walked_s, cpu, wall);
  return 0;
}
