// Options of the high-level supervisor (paper Sec. II-B, IV-B, V). Defaults are documented in
// docs/supervisor.md with the reasons for them.
#pragma once

#include <cstdint>

namespace biped {

enum class SupervisorMode : int {
  kOff = 0,      // one fixed controller
  kBinary = 1,   // the paper's binary search over three estimators
  kBracket = 2,  // ours: winner and two neighbours at a spacing that halves each step (default)
  kBank9 = 3,    // one estimator per library mass, every step
  kBank401 = 4,  // one estimator per gram of [0, 400] g, every step
  kRandom = 5,   // a uniformly random controller every step (the dwell-time safety check)
};

const char* supervisorModeName(SupervisorMode m);
bool parseSupervisorMode(const char* text, SupervisorMode& out);

struct SupervisorConfig {
  SupervisorMode mode = SupervisorMode::kBracket;
  double lambda = 10.0;                 // A_p = -lambda I, 1/s
  double window_fraction = 0.8;         // T_h as a fraction of the active gait's nominal step duration
  int dwell_steps = 1;                  // N_d: steps a controller stays in the loop at least
  double switch_hysteresis_kg = 0.002;  // a new controller must be this much closer to p_hat
  int fixed_controller = 0;             // for kOff
  std::uint64_t random_seed = 1;        // for kRandom
  double bracket_start_spacing_kg = 0.2;
  double bracket_min_spacing_kg = 0.05;
  // Re-adaptation: after the search has settled, the winner's monitoring signal exceeding
  // restart_factor times its settled level (and restart_floor) restarts the search.
  double restart_factor = 20.0;
  double restart_floor = 1e-4;
  // Estimating (filtered velocities): the settled level is the window's noise level, measured
  // (SettledLevel: the median of the last settled windows' winners), and the winner's signal
  // exceeding restart_noise_factor times it restarts the search (docs/supervisor.md, "Under noise").
  double restart_noise_factor = 4.0;
  // With estimated (filtered) velocities the impact's jump takes the filter a few time constants
  // to pass: the window starts this long after touchdown (exact velocities: at touchdown).
  double filtered_settle_s = 0.01;
  // Fit unknown joint friction per candidate (actuator_fit.h) when the firmware estimates its
  // state from raw sensors; with the ideal SIL's exact state and model it stays off.
  bool fit_friction_when_estimating = true;
  // The robot's own estimate correction beyond its bias (its robot file, from commissioning; both
  // take effect only while an estimate bias is set, Supervisor::setEstimateBias): the estimate
  // reads bias + estimate_gain x p on this robot, and the decision takes the mean of the last
  // estimate_average_windows settled windows' estimates (1: each window's own; a restart of the
  // search starts the mean again). Defaults: none (docs/commissioning.md, "The harsh robot").
  double estimate_gain = 1.0;
  int estimate_average_windows = 1;
};

}  // namespace biped
