// The ODE software-in-the-loop plant: the robot as rigid bodies in the Open Dynamics Engine,
// toes in compliant (effectively rigid) frictional contact with the ground, the motor command
// held for each call, steps and failures detected from the simulated bodies. Implements the same
// interface and the same step/failure semantics as the reference hybrid plant (sil/reference), so
// the firmware and the tools can run on either. See sil/ode/README.md.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ode/ground_contact.h"
#include "ode/ode_plant_options.h"
#include "ode/ode_robot.h"
#include "plant_interface.h"

namespace biped::sim {

class OdePlant final : public Plant {
 public:
  // `payload_at_step(k, t)`: the true payload (kg) during 0-based step k, t seconds after its start.
  OdePlant(OdePlantOptions options, PayloadAtStep payload_at_step);

  const char* name() const override { return "ode"; }
  // Post-impact start: model coordinates with `stance` on the ground, its toe at world x = 0
  // (at options.initial_toe_height_m, normally 0) and at rest.
  void reset(const Vec7<double>& q, const Vec7<double>& qd, Leg stance) override;
  SensedState sense() const override;
  // Physical-order torques (clamped to the actuator limits) held for `duration`, integrated in
  // equal substeps of at most options.dt_s. Stops at the first failure.
  void advanceHeld(const MotorCommand& command, double duration) override;

  int stepsCompleted() const override { return steps_completed_; }
  const std::vector<StepRecord>& steps() const override { return steps_; }
  const Failure& failure() const override { return failure_; }
  double time() const override { return time_; }
  double currentPayload() const override { return current_.payload_kg; }
  void onStep(std::function<void(const StepRecord&)> callback) override { on_step_ = std::move(callback); }

  // Diagnostics.
  Leg stance() const { return stance_; }
  const OdePlantOptions& options() const { return options_; }
  // A push or hole set during the walk (walk --push-at-step): in force from the next world step.
  void setDisturbances(const PlantDisturbances& d) { options_.disturbances = d; }
  const ode::OdeRobot& robot() const { return *robot_; }
  Vec2<double> toePosition(Leg leg) const;
  Vec2<double> hipPosition() const;
  Vec2<double> toeVelocity(Leg leg) const;
  Vec2<double> contactForce(Leg leg) const { return contact_->force(leg); }  // ground on toe, last ODE step
  double mechanicalEnergy() const;                                           // T + V of all bodies, V = 0 at the ground
  double payloadBodyMass() const { return robot_->payloadBodyMass(); }
  void modelState(Vec7<double>& q, Vec7<double>& qd) const;  // current stance leg's coordinates
  // The state (old stance leg's coordinates) just before the last touchdown's impact, at the
  // crossing of the plane inside its substep: for checks against the model's impact map.
  const Vec7<double>& preTouchdownQ() const { return pre_touchdown_q_; }
  const Vec7<double>& preTouchdownQd() const { return pre_touchdown_qd_; }
  // The actuators as they are (truth errors): the torque delivered for a command at a rate (torque
  // constant, torque-speed line) and the friction at a rate (the fit's form times its scale, or
  // Stribeck with stiction), physical joint p.
  double motorTorque(int p, double command, double rate) const;
  double friction(int p, double rate) const;
  // What a motor-side encoder reads, joint side: the rotor (the joint itself with a rigid gear).
  // Incremental, zeroed when the gear is wound at the first command, so the reading has no step there.
  double motorAngle(int p) const;

 private:
  void substep(const double torque[kNumPhysicalJoints], double h);
  bool integrate(const double torque[kNumPhysicalJoints], double h, Vec7<double>& pre_q, Vec7<double>& pre_qd,
                 double& swing_landing);
  bool worldStep(const double torque[kNumPhysicalJoints], double s, const bool in_contact[2]);
  void driveJoints(const double torque[kNumPhysicalJoints], double s);
  void driveCompliantJoint(int p, double command, double s);
  void accumulate(const double torque[kNumPhysicalJoints], const double rate_before[kNumPhysicalJoints], double h,
                  bool touchdown_substep);
  void checkFailures();
  void finishStep(double touchdown_time);
  void startStep(int k);
  void updatePayload();  // a change within the step, before a substep
  void fail(const std::string& reason);
  // A toe on or below the ground under it (and not over a hole).
  bool onGround(const Vec2<double>& toe) const;

  OdePlantOptions options_;
  PayloadAtStep payload_at_step_;
  std::unique_ptr<ode::OdeRobot> robot_;  // owns the world; destroyed after contact_
  std::unique_ptr<ode::GroundContact> contact_;
  ode::GroundProfile ground_;  // the plane z = 0 unless the profile tilts or steps it
  // The state every world step starts from: a step split at a touchdown or re-solved for
  // Coulomb's law goes back to it (integrate() saves it before each world step).
  ode::OdeRobot::Snapshot snapshot_{};

  Leg stance_ = kLeftLeg;
  double time_ = 0.0;
  double step_start_ = 0.0;
  double stance_touchdown_x_ = 0.0;  // where the stance toe touched down (slip reference)
  bool swing_left_ground_ = false;   // the swing toe has been above the ground during this step
  bool rotors_preloaded_ = false;    // compliant gears wound to the first command (actuator-dynamics)
  // Rotor minus joint angle when wound: the motor encoders' zero (motorAngle).
  double motor_zero_[kNumPhysicalJoints] = {};
  StepRecord current_;
  std::vector<StepRecord> steps_;
  int steps_completed_ = 0;
  Failure failure_;
  std::function<void(const StepRecord&)> on_step_;
  Vec7<double> pre_touchdown_q_ = Vec7<double>::Zero();
  Vec7<double> pre_touchdown_qd_ = Vec7<double>::Zero();
};

}  // namespace biped::sim
