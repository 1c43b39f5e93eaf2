// One walk of the firmware's control code against a plant, in one process: the engine behind
// `walk`, `cross-mass` and the campaigns.
#pragma once

#include <string>
#include <vector>

#include "control/gait.h"
#include "estimation/state_estimator.h"
#include "payload_schedule.h"
#include "robot_profile.h"
#include "supervisor/supervisor_config.h"

namespace biped::walk {

enum class ControlMode {
  kFirmware,  // the firmware's WalkingController ticking at rate_hz, torques held between ticks
  kIdeal,     // the control law evaluated at every integration stage (reference plant only)
};

struct WalkOptions {
  std::string plant = "reference";
  plant::PayloadSchedule payload{0.0};
  int steps = 30;
  int controller = 0;
  double rate_hz = 1000.0;
  double plant_dt_s = 1e-4;
  double friction_mu = 0.8;  // the stance foot slips beyond this ratio
  ControlMode mode = ControlMode::kFirmware;
  // The robot as it is (ODE plant only): plant errors and sensors; default ideal.
  sim::RobotProfile robot = sim::drawRobotProfile(sim::RobotProfileOptions{});
  // The firmware's state estimate (auto: estimated when the sensors give no joint velocities).
  EstimationSettings estimation;
  SupervisorConfig supervisor = [] {
    SupervisorConfig c;
    c.mode = SupervisorMode::kOff;
    return c;
  }();
};

struct StepReport {
  int k = 0;
  int controller_index = 0;
  double controller_payload_kg = 0.0;
  double payload_kg = 0.0;  // the plant's true payload (for reports; never given to the firmware)
  double energy_J = 0.0, duration_s = 0.0, length_m = 0.0;
  double min_normal_force_N = 0.0, max_friction_ratio = 0.0, max_abs_torque_Nm = 0.0, min_swing_clearance_m = 0.0;
  double fixed_point_distance = 0.0;  // |x+ - x*| / |x*| of the controller active in this step
  // The supervisor's window in this step (empty for off and random).
  double p_hat_kg = -1.0;
  bool at_edge = false;
  std::vector<double> estimator_set_kg, monitoring;
};

struct WalkResult {
  std::string plant;
  int steps_completed = 0;
  bool fell = false;
  std::string fall_reason;
  double fall_time_s = 0.0;
  std::vector<StepReport> steps;
  double wall_seconds = 0.0;
};

// trace (optional): CSV per tick of time, step, controller, theta and every active estimator's
// candidate mass, |e_p| and l_p (firmware mode only).
WalkResult runWalk(const GaitParameters* library, int count, const WalkOptions& options, std::ostream* trace = nullptr);

// Mean energy per step over the last `window` steps (the steady value).
double steadyEnergyPerStep(const WalkResult& r, int window = 10);

void writeWalkJson(std::ostream& out, const WalkOptions& options, const WalkResult& result);

}  // namespace biped::walk
