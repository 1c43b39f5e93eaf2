// sil-plant's report at the end of a run: the per-step lines and the summary on stdout, and the
// JSON report (--json: the walk's format, the per-step records from sil/step_report_json.h).
#pragma once

#include <ostream>
#include <vector>

#include "ode/ode_plant.h"
#include "plant_bus.h"
#include "plant_cli.h"
#include "plant_publisher.h"
#include "plant_tick_loop.h"
#include "step_report.h"

namespace biped::sim {

struct PlantRun {
  const SilPlantOptions& options;
  const OdePlant& plant;
  const Inbox& inbox;
  const PublishCounts& published;
  const TickLoopResult& loop;
  std::vector<StepReport> steps;  // with the supervisor's window of each step where it arrived
};

// Adds the supervisor's window of each step (from the status messages) to its report.
void attachWindows(const Inbox& inbox, std::vector<StepReport>& steps);

void printSummary(const PlantRun& run);
void writePlantJson(std::ostream& out, const PlantRun& run);

// 0 all steps walked, 3 fall, 5 the firmware stopped answering, 1 stopped early.
int exitCode(const PlantRun& run);

}  // namespace biped::sim
