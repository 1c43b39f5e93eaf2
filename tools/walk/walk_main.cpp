// walk: the firmware's control code against a plant, in one process (see --help).
#include <fstream>
#include <iostream>

#include "common/cli_args.h"
#include "gait_library.h"
#include "walk/walk_session.h"

namespace {

int usageError(const std::string& m) {
  std::cerr << "walk: " << m << "\n";
  return biped::cli::kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace biped;
  cli::Args args({{"plant", true, "reference (the exact hybrid model)", "NAME"},
                  {"payload-kg", true, "true payload of the plant (default 0)", "KG"},
                  {"payload-schedule", true, "payload changes, e.g. 0:0,10:0.3,25:0 (step:kg)", "SPEC"},
                  {"steps", true, "steps to walk (default 30)", "N"},
                  {"controller", true, "library controller index, 0 = lightest (default 0)", "R"},
                  {"rate-hz", true, "firmware control rate (default 1000)", "HZ"},
                  {"plant-dt", true, "plant integration step (default 1e-4)", "S"},
                  {"control-mode", true, "firmware (ticks at --rate-hz) or ideal (law at every RK4 stage)", "MODE"},
                  {"json", true, "write the per-step report here", "FILE"},
                  {"quiet", false, "no per-step output", ""},
                  {"help", false, "show this help", ""}});
  const char* summary =
      "Walks the firmware's controller against a plant in one process and reports every step.\n"
      "Exit codes: 0 all steps walked, 3 fall, 2 bad arguments.";
  if (!args.parse(argc, argv)) return usageError(args.error());
  if (args.has("help")) {
    std::cout << args.usage("walk", summary);
    return 0;
  }
  walk::WalkOptions o;
  double steps = 30, controller = 0, payload = 0.0;
  if (!args.number("steps", 30, steps) || !args.number("controller", 0, controller) ||
      !args.number("rate-hz", 1000, o.rate_hz) || !args.number("plant-dt", 1e-4, o.plant_dt_s) ||
      !args.number("payload-kg", 0.0, payload))
    return usageError(args.error());
  o.plant = args.string("plant", "reference");
  if (o.plant != "reference") return usageError("--plant must be 'reference' (got '" + o.plant + "')");
  if (steps < 1 || steps != static_cast<int>(steps)) return usageError("--steps must be a positive integer");
  if (controller < 0 || controller >= gains::kGaitCount || controller != static_cast<int>(controller))
    return usageError("--controller must be an integer in [0, " + std::to_string(gains::kGaitCount - 1) + "]");
  if (o.rate_hz < 100 || o.rate_hz > 20000) return usageError("--rate-hz must be within [100, 20000]");
  if (o.plant_dt_s <= 0 || o.plant_dt_s > 1.0 / o.rate_hz) return usageError("--plant-dt must be in (0, 1/rate]");
  const std::string mode = args.string("control-mode", "firmware");
  if (mode == "ideal") o.mode = walk::ControlMode::kIdeal;
  else if (mode != "firmware") return usageError("--control-mode must be firmware or ideal");
  if (args.has("payload-kg") && args.has("payload-schedule")) return usageError("give --payload-kg or --payload-schedule, not both");
  if (args.has("payload-schedule")) {
    std::string error;
    if (!plant::PayloadSchedule::parse(args.string("payload-schedule"), o.payload, error)) return usageError(error);
  } else {
    if (payload < 0.0 || payload > 5.0) return usageError("--payload-kg must be within [0, 5]");
    o.payload = plant::PayloadSchedule(payload);
  }
  o.steps = static_cast<int>(steps);
  o.controller = static_cast<int>(controller);

  const walk::WalkResult r = walk::runWalk(gains::kGaits, gains::kGaitCount, o);
  if (!args.has("quiet")) {
    for (const walk::StepReport& s : r.steps)
      std::cout << "step " << s.k << ": controller " << s.controller_index << " (" << s.controller_payload_kg * 1000
                << " g), energy " << s.energy_J << " J, " << s.length_m << " m in " << s.duration_s << " s\n";
  }
  std::cout << "walk: " << r.steps_completed << "/" << o.steps << " steps on the " << r.plant << " plant, payload "
            << o.payload.describe() << " kg" << (r.fell ? ", FELL: " + r.fall_reason : ", no fall")
            << ", steady energy " << walk::steadyEnergyPerStep(r) << " J/step (" << r.wall_seconds << " s wall)\n";
  if (args.has("json")) {
    std::ofstream out(args.string("json"));
    if (!out) {
      std::cerr << "walk: cannot write " << args.string("json") << "\n";
      return 1;
    }
    walk::writeWalkJson(out, o, r);
  }
  return r.fell ? 3 : 0;
}
