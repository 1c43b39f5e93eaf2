// One walk of the firmware's control code against a plant, in one process: the engine behind
// `walk`, `cross-mass` and the campaigns.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "control/gait.h"
#include "estimation/state_estimator.h"
#include "ode/ode_plant_options.h"
#include "payload_schedule.h"
#include "robot_profile.h"
#include "step_report.h"
#include "supervisor/supervisor_config.h"
#include "walk/speed_schedule.h"
#include "walking/walking_controller.h"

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
  double plant_dt_s = 0.0;   // > 0: the plant's integration step; 0: the plant's own default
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
  // A push on the torso (ODE plant only; sil/ode/disturbances.h): at push.push_start_s of simulated
  // time, or, with push_at_step >= 1, starting push_phase x the step before's duration into 0-based
  // step push_at_step (push_start_s is then set when that step starts).
  sim::PlantDisturbances push;
  int push_at_step = -1;
  double push_phase = 0.5;
  // The commissioned robot (--robot-file): the firmware's model and IMU offset; nullptr: nominal.
  const RobotIdentity* robot_identity = nullptr;
  // The speed x mass library and the speeds commanded (firmware mode): each step walks the active
  // controller's gait at its step's speed; nullptr: the mass library's gaits at their one speed.
  const SpeedLibrary* speed_library = nullptr;
  SpeedSchedule speed;
  SpeedRegulatorSettings speed_regulator;  // the step-to-step regulator (with a speed library)
  // Called after every firmware tick (firmware mode): what commissioning records.
  std::function<void(const WalkingController::Tick&, const WalkingController&)> on_tick;
};

// One step of the walk: the report every per-step JSON shares (sil/step_report.h).
using StepReport = sim::StepReport;

struct WalkResult {
  std::string plant;
  int steps_completed = 0;
  bool fell = false;
  std::string fall_reason;
  double fall_time_s = 0.0;
  std::vector<StepReport> steps;
  double wall_seconds = 0.0;
  bool robot_mismatch = false;  // with a robot file: the firmware found it is another robot's
  double push_start_s = -1.0;   // when the push started (< 0: none, or the walk ended first)
};

// trace (optional): CSV per tick of time, step, controller, theta and every active estimator's
// candidate mass, |e_p| and l_p (firmware mode only).
WalkResult runWalk(const GaitParameters* library, int count, const WalkOptions& options, std::ostream* trace = nullptr);

// Mean energy per step over the last `window` steps (the steady value).
double steadyEnergyPerStep(const WalkResult& r, int window = 10);

void writeWalkJson(std::ostream& out, const WalkOptions& options, const WalkResult& result);

}  // namespace biped::walk
