// The readable gain table of one controller (JSON): what the design produced, what the closed
// loop showed, the margins left on every constraint, and provenance.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "control/gait.h"
#include "hzd/closed_loop_check.h"
#include "hzd/gait_design.h"

namespace biped::hzd {

struct GaitTable {
  DesignSettings settings;
  FeedbackGains gains;
  std::string source_revision = "unknown";
  std::string warm_start = "default";
  std::vector<double> design_variables;
  std::vector<double> initial_design_variables;  // where the optimizer started (for --repeat)
  GaitParameters gait{};
  bool feasible = false;
  double max_violation = 0.0;
  // On the designed orbit (zero dynamics).
  double restricted_multiplier = 0.0;
  double step_duration_s = 0.0, step_length_m = 0.0, speed_mps = 0.0;
  double u2_per_step = 0.0, u2_per_meter = 0.0;
  // On the full-order closed loop (reference plant).
  bool closed_loop_ok = false;
  std::string closed_loop_failure;
  double spectral_radius = 0.0;
  std::vector<double> eigenvalue_magnitudes;
  double fixed_point_residual = 0.0;
  double energy_per_step_J = 0.0, cost_of_transport = 0.0;
  plant::StepRecord closed_loop_step;
  std::vector<std::pair<std::string, double>> margins;  // min over the step of -g (scaled), per kind
};

GaitTable makeGaitTable(const DesignSettings& settings, const DesignResult& design, FeedbackGains gains,
                        const ClosedLoopCheck& check);

void writeGaitTable(std::ostream& out, const GaitTable& table);

// Reads the parts needed to warm-start, regenerate the header and check the library.
bool readGaitTable(const std::string& path, GaitTable& table, std::string& error);

}  // namespace biped::hzd
