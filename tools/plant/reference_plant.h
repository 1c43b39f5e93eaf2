// The reference plant: the exact hybrid model. Stance toe pinned, RK4 at a fixed step,
// touchdown located in time by bisection, the rigid impact map applied, and failures detected
// (fall, slip or lift-off of the stance foot, scuffing, stall). Used to verify designs and by
// `walk --plant reference`.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "io/sensed_state.h"
#include "model/model.h"
#include "plant/payload_schedule.h"

namespace biped::plant {

struct ReferencePlantOptions {
  double dt_s = 1e-4;
  double friction_mu = 0.8;          // stance foot slips beyond this ratio
  double min_hip_height_m = 0.45;
  double max_torso_pitch_rad = 1.0;
  double max_step_duration_s = 3.0;
  double clearance_window_m = 0.10;  // swing clearance is measured while |x_swing| is within this
};

struct StepRecord {
  int k = 0;                  // 0-based step index
  double payload_kg = 0.0;
  double start_time_s = 0.0;
  double duration_s = 0.0;
  double length_m = 0.0;
  double energy_J = 0.0;      // integral of sum |u_i qd_i|
  double u2 = 0.0;            // integral of |u|^2
  double min_normal_force_N = 1e300;
  double max_friction_ratio = 0.0;
  double max_abs_torque_Nm = 0.0;
  double min_swing_clearance_m = 1e300;
  double impact_friction_ratio = 0.0;
  Vec7<double> q_post = Vec7<double>::Zero();   // model coordinates right after the impact
  Vec7<double> qd_post = Vec7<double>::Zero();
};

struct Failure {
  bool failed = false;
  std::string reason;
  double time_s = 0.0;
};

// Model-order torques from the model-coordinate state (the plant knows which leg is stance).
using ModelTorqueLaw = std::function<Vec6<double>(const Vec7<double>& q, const Vec7<double>& qd)>;

class ReferencePlant {
 public:
  ReferencePlant(ReferencePlantOptions options, PayloadSchedule payload);

  void reset(const Vec7<double>& q, const Vec7<double>& qd, Leg stance = kLeftLeg);

  // Integrates for `duration` with the law evaluated at every RK4 stage. Stops early on failure.
  void advance(const ModelTorqueLaw& law, double duration);
  // Zero-order hold of a physical command (mapped to the current stance leg, also after impact).
  void advanceHeld(const MotorCommand& command, double duration);

  // Called after every impact, with the finished step.
  void onStep(std::function<void(const StepRecord&)> callback) { on_step_ = std::move(callback); }

  SensedState sense() const;
  const Vec7<double>& q() const { return q_; }
  const Vec7<double>& qd() const { return qd_; }
  Leg stance() const { return stance_; }
  double time() const { return time_; }
  int stepsCompleted() const { return static_cast<int>(steps_.size()); }
  const std::vector<StepRecord>& steps() const { return steps_; }
  const Failure& failure() const { return failure_; }
  double currentPayload() const { return payload_.massAtStep(stepsCompleted()); }
  Vec2<double> hipPosition() const;  // world frame (stance toe position tracked across steps)

 private:
  struct State {
    Vec7<double> q, qd;
    double energy, u2;
  };
  State derivative(const State& x, const ModelTorqueLaw& law) const;
  State rk4(const State& x, double h, const ModelTorqueLaw& law) const;
  void substep(const ModelTorqueLaw& law, double h);
  void checkStep(const ModelTorqueLaw& law);
  void applyImpact();
  void fail(const std::string& reason);

  ReferencePlantOptions options_;
  PayloadSchedule payload_;
  Vec7<double> q_, qd_;
  Leg stance_ = kLeftLeg;
  double time_ = 0.0;
  double step_start_ = 0.0;
  double stance_toe_x_ = 0.0;  // world x of the stance toe
  StepRecord current_;
  std::vector<StepRecord> steps_;
  Failure failure_;
  std::function<void(const StepRecord&)> on_step_;
};

}  // namespace biped::plant
