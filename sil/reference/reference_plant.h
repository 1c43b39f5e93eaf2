// The reference plant: the exact hybrid model. Stance toe pinned, RK4 at a fixed step,
// touchdown located in time by bisection, the rigid impact map applied, and failures detected
// (fall, slip or lift-off of the stance foot, scuffing, stall). Used to verify designs and by
// `walk --plant reference`.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "failure_limits.h"
#include "sensing/sensed_state.h"
#include "model/model.h"
#include "payload_schedule.h"
#include "plant_interface.h"

namespace biped::plant {

struct ReferencePlantOptions {
  double dt_s = 1e-4;
  double friction_mu = 0.8;          // stance foot slips beyond this ratio
  // Failures: sil/failure_limits.h (the same limits as the ODE plant).
  double min_hip_height_m = sim::kPlantFailureLimits.min_hip_height_m;
  double max_torso_pitch_rad = sim::kPlantFailureLimits.max_torso_pitch_rad;
  double max_step_duration_s = sim::kPlantFailureLimits.max_step_duration_s;
  double clearance_window_m = 0.10;  // swing clearance is measured while |x_swing| is within this
};

using sim::Failure;
using sim::StepRecord;

// Model-order torques from the model-coordinate state (the plant knows which leg is stance).
using ModelTorqueLaw = std::function<Vec6<double>(const Vec7<double>& q, const Vec7<double>& qd)>;

class ReferencePlant final : public sim::Plant {
 public:
  ReferencePlant(ReferencePlantOptions options, PayloadSchedule payload);

  const char* name() const override { return "reference"; }
  void reset(const Vec7<double>& q, const Vec7<double>& qd, Leg stance) override;
  void reset(const Vec7<double>& q, const Vec7<double>& qd) { reset(q, qd, kLeftLeg); }

  // Integrates for `duration` with the law evaluated at every RK4 stage. Stops early on failure.
  void advance(const ModelTorqueLaw& law, double duration);
  // Zero-order hold of a physical command (mapped to the current stance leg, also after impact).
  void advanceHeld(const MotorCommand& command, double duration) override;

  // Called after every impact, with the finished step.
  void onStep(std::function<void(const StepRecord&)> callback) override { on_step_ = std::move(callback); }

  SensedState sense() const override;
  const Vec7<double>& q() const { return q_; }
  const Vec7<double>& qd() const { return qd_; }
  Leg stance() const { return stance_; }
  double time() const override { return time_; }
  int stepsCompleted() const override { return static_cast<int>(steps_.size()); }
  const std::vector<StepRecord>& steps() const override { return steps_; }
  const Failure& failure() const override { return failure_; }
  double currentPayload() const override { return current_.payload_kg; }
  Vec2<double> hipPosition() const;  // world frame (stance toe position tracked across steps)

 private:
  struct State {
    Vec7<double> q, qd;
    double energy, u2;
  };
  State derivative(const State& x, const ModelTorqueLaw& law) const;
  // One RK4 step of length h from x, whose derivative (the first stage) is k1.
  State rk4(const State& x, const State& k1, double h, const ModelTorqueLaw& law) const;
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
  State k1_{};             // derivative at (q_, qd_) under the law of the current advance()
  bool k1_valid_ = false;  // k1_ holds it (set by checkStep, cleared by impact, reset and advance)

  // The touchdown search stops when the swing toe is this little below the ground, or the
  // bracket this short; at most this many trial steps.
  static constexpr double kTouchdownToe_m = 1e-12;
  static constexpr double kTouchdownTime_s = 1e-15;
  static constexpr int kMaxTouchdownIterations = 64;
};

}  // namespace biped::plant
