// What every simulated plant offers the firmware-in-the-loop tools: sensors, held motor
// commands, step events with their figures, and failure detection. Implemented by the reference
// hybrid plant (sil/reference) and the ODE rigid-body plant (sil/ode).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sensing/sensed_state.h"
#include "model/coordinates.h"

namespace biped::sim {

inline constexpr double kTouchdownWindow_s = 0.03;

struct StepRecord {
  int k = 0;                  // 0-based step index
  double payload_kg = 0.0;    // the plant's true payload at the step's end (it may change within it)
  double start_time_s = 0.0;
  double duration_s = 0.0;
  double length_m = 0.0;      // new stance toe x minus old stance toe x
  double energy_J = 0.0;      // integral of sum |u_i qd_i| over the actuated joints
  double u2 = 0.0;            // integral of |u|^2
  double min_normal_force_N = 1e300;
  double max_friction_ratio = 0.0;
  double max_abs_torque_Nm = 0.0;
  // The largest |u| in the step's first kTouchdownWindow_s: what the touchdown that began the step
  // provokes (a velocity estimate that lags the impact's jump shows here as a spike).
  double touchdown_peak_torque_Nm = 0.0;
  double min_swing_clearance_m = 1e300;  // swing toe height while it passes the stance toe
  double impact_friction_ratio = 0.0;
  Vec7<double> q_post = Vec7<double>::Zero();   // model coordinates right after touchdown
  Vec7<double> qd_post = Vec7<double>::Zero();
};

struct Failure {
  bool failed = false;
  std::string reason;
  double time_s = 0.0;
};

class Plant {
 public:
  virtual ~Plant() = default;
  virtual const char* name() const = 0;
  // Starts on a post-impact state in model coordinates, `stance` on the ground.
  virtual void reset(const Vec7<double>& q, const Vec7<double>& qd, Leg stance) = 0;
  virtual SensedState sense() const = 0;
  // Applies a physical command (zero-order hold) for `duration` seconds.
  virtual void advanceHeld(const MotorCommand& command, double duration) = 0;
  virtual int stepsCompleted() const = 0;
  virtual const std::vector<StepRecord>& steps() const = 0;
  virtual const Failure& failure() const = 0;
  virtual double time() const = 0;
  virtual double currentPayload() const = 0;
  // Called after every touchdown with the finished step.
  virtual void onStep(std::function<void(const StepRecord&)> callback) = 0;
};

}  // namespace biped::sim
