#include "plant_report.h"

#include <cstdio>
#include <string>

#include "common/json_writer.h"
#include "step_report_json.h"

namespace biped::sim {

void attachWindows(const Inbox& inbox, std::vector<StepReport>& steps) {
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const auto it = inbox.window_by_step.find(static_cast<int>(k) + 1);
    if (it == inbox.window_by_step.end()) continue;
    steps[k].p_hat_kg = it->second.p_hat_kg;
    steps[k].at_edge = it->second.at_edge;
    steps[k].estimator_set_kg = it->second.candidates_kg;
    steps[k].monitoring = it->second.monitoring;
  }
}

void printSummary(const PlantRun& run) {
  const SilPlantOptions& o = run.options;
  const OdePlant& plant = run.plant;
  if (!o.quiet)
    for (const StepReport& s : run.steps) {
      const std::string p_hat =
          s.p_hat_kg < 0 ? "-" : std::to_string(static_cast<int>(std::lround(s.p_hat_kg * 1000))) + " g";
      std::printf("step %d: controller %d, payload %.0f g, p_hat %s, energy %.2f J, %.3f m in %.3f s\n", s.k + 1,
                  s.controller_index, s.payload_kg * 1000, p_hat.c_str(), s.energy_J, s.length_m, s.duration_s);
    }
  const std::string fall = plant.failure().failed ? "FELL: " + plant.failure().reason : "no fall";
  const std::string lost = run.loop.firmware_lost ? ", FIRMWARE LOST: " + run.loop.lost_reason : "";
  std::printf("sil-plant: %d/%d steps on ODE (%s), payload %s kg, %s, %.1f s simulated in %.1f s wall (%.1fx real time)%s\n",
              plant.stepsCompleted(), o.steps, o.realtime ? "realtime" : "lockstep", o.payload.describe().c_str(),
              fall.c_str(), plant.time(), run.loop.wall_s, plant.time() / run.loop.wall_s, lost.c_str());
  if (run.loop.republished > 0)
    std::printf("sil-plant: waited up to %.2f s for a command; re-sent the waiting state %lld time(s) (firmware restarted?)\n",
                static_cast<double>(run.loop.longest_wait_ns) * 1e-9, static_cast<long long>(run.loop.republished));
}

void writePlantJson(std::ostream& o, const PlantRun& run) {
  const SilPlantOptions& opt = run.options;
  const OdePlant& plant = run.plant;
  const TickLoopResult& l = run.loop;
  const PublishCounts& p = run.published;
  const PlantDisturbances& d = opt.plant.disturbances;
  o << "{\n  \"plant\": \"ode\",\n  \"transport\": \"lcm\",\n  \"robot\": " << robotProfileJson(opt.robot)
    << ",\n  \"mode\": " << json::quoted(opt.realtime ? "realtime" : "lockstep")
    << ",\n  \"plant_dt_s\": " << json::number(opt.plant.dt_s)
    << ",\n  \"payload_kg\": " << json::number(opt.payload.massAtStep(0))
    << ",\n  \"payload_schedule\": " << json::quoted(opt.payload.describe()) << ",\n  \"steps_requested\": " << opt.steps
    << ",\n  \"steps_completed\": " << plant.stepsCompleted() << ",\n  \"fell\": " << (plant.failure().failed ? "true" : "false")
    << ",\n  \"fall_reason\": " << (plant.failure().failed ? json::quoted(plant.failure().reason) : "null")
    << ",\n  \"fall_time_s\": " << (plant.failure().failed ? json::number(plant.failure().time_s) : "null")
    << ",\n  \"firmware_lost\": " << (l.firmware_lost ? json::quoted(l.lost_reason) : "null")
    << ",\n  \"commands_received\": " << run.inbox.commands << ",\n  \"bad_commands\": " << run.inbox.bad_commands
    << ",\n  \"stale_command_ticks\": " << l.stale_command_ticks << ",\n  \"plant_stalls\": " << l.stalls
    << ",\n  \"ticks_skipped\": " << l.ticks_skipped << ",\n  \"max_wakeup_late_s\": " << json::number(static_cast<double>(l.max_late_ns) * 1e-9) << ",\n  \"states_republished\": " << l.republished
    << ",\n  \"longest_command_wait_s\": " << json::number(static_cast<double>(l.longest_wait_ns) * 1e-9)
    << ",\n  \"step_records_kept\": " << run.steps.size() << ",\n  \"states_sent\": " << p.states_sent
    << ",\n  \"state_publish_failures\": " << p.state_publish_failures
    << ",\n  \"truth_published\": " << (opt.publish_truth ? "true" : "false")
    << ",\n  \"truth_publish_failures\": " << p.truth_publish_failures << ",\n  \"command_stale_ms\": " << json::number(opt.command_stale_ms)
    << ",\n  \"faults\": {\"faulted_ticks\": " << p.faulted_ticks << ", \"lost\": " << p.lost << ", \"duplicated\": " << p.duplicated
    << ", \"reordered\": " << p.reordered << ", \"delayed\": " << p.delayed << ", \"unanswered\": " << l.unanswered << "}"
    << ",\n  \"disturbances\": {\"push_start_s\": " << (d.push_start_s >= 0 ? json::number(d.push_start_s) : "null")
    << ", \"push_duration_s\": " << json::number(d.push_duration_s) << ", \"push_force_N\": " << json::number(d.push_force_N)
    << ", \"hole_start_m\": " << json::number(d.hole_start_m) << ", \"hole_width_m\": " << json::number(d.hole_width_m) << "}"
    << ",\n  \"sim_seconds\": " << json::number(plant.time()) << ",\n  \"wall_seconds\": " << json::number(l.wall_s) << ",\n";
  writeStepsJson(o, run.steps);
  o << "\n}\n";
}

int exitCode(const PlantRun& run) {
  if (run.loop.firmware_lost) return 5;
  if (run.plant.failure().failed) return 3;
  return run.plant.stepsCompleted() >= run.options.steps ? 0 : 1;
}

}  // namespace biped::sim
