// One realistic-robot walk on the ODE plant, driven tick by tick by a test: the profile drawn
// for a robot seed (every group), the plant with its body errors, the sensors with their latency,
// and the firmware's walking controller estimating its own state. The test runs the controller's
// tick itself (to score it, or count its allocations); the rig keeps the truth of each sample
// until the sample reaches the firmware, one latency later.
#pragma once

#include <cmath>
#include <cstdint>
#include <deque>

#include "gait_library.h"
#include "ode/ode_plant.h"
#include "ode/sensor_truth_source.h"
#include "robot_profile.h"
#include "sensors/robot_sensors.h"
#include "walking/walking_controller.h"

namespace biped::sim {

struct RealisticWalkOptions {
  std::uint64_t robot_seed = 1;
  int controller = 0;  // the first controller and the plant's start gait (its fixed point)
  double payload_kg = 0.25;
  SupervisorConfig supervisor{};
};

class RealisticWalkRig {
 public:
  explicit RealisticWalkRig(const RealisticWalkOptions& o)
      : robot_(drawRobotProfile(realisticProfile(), o.robot_seed)),
        plant_(plantOptions(robot_), [payload = o.payload_kg](int, double) { return payload; }),
        sensors_(robot_.sensors, 1000.0, robot_.sensor_seed),
        controller_(gains::kGaits, gains::kGaitCount, o.supervisor, o.controller, kLeftLeg, TouchdownSettings{},
                    estimation(robot_)) {
    const GaitParameters& gait = gains::kGaits[o.controller];
    plant_.reset(Eigen::Map<const Vec7<double>>(gait.fixed_point), Eigen::Map<const Vec7<double>>(gait.fixed_point + 7),
                 kLeftLeg);
  }

  bool walking(int steps) const { return plant_.stepsCompleted() < steps && !plant_.failure().failed; }

  // What the firmware receives this tick (the plant's time stamp as sil-plant sends it).
  SensedState sample() {
    truths_.push_back(sensorTruth(plant_));
    SensedState s = sensors_.sample(truths_.back());
    s.time_s = static_cast<double>(std::llround(plant_.time() * 1e6) + 1) * 1e-6;
    return s;
  }
  // The truth at the instant this tick's sample was taken.
  const SensorTruth& truthOfSample() const { return delayed() ? truths_.front() : truths_.back(); }
  // Holds the command for one 1 ms tick.
  void advance(const MotorCommand& command) {
    if (delayed()) truths_.pop_front();
    plant_.advanceHeld(command, 1e-3);
  }

  WalkingController& controller() { return controller_; }
  const OdePlant& plant() const { return plant_; }
  const RobotSensors& sensors() const { return sensors_; }

 private:
  static RobotProfileOptions realisticProfile() {
    RobotProfileOptions options;
    options.profile = "realistic";
    options.groups = kAllGroups;
    return options;
  }
  static OdePlantOptions plantOptions(const RobotProfile& robot) {
    OdePlantOptions o;
    o.truth_errors = robot.truth;
    return o;
  }
  static EstimationSettings estimation(const RobotProfile& robot) {
    EstimationSettings e;
    e.mode = EstimationMode::kEstimated;
    e.sensor_latency_ticks = robot.sensors.latency_ticks;
    return e;
  }
  bool delayed() const { return truths_.size() > static_cast<std::size_t>(robot_.sensors.latency_ticks); }

  RobotProfile robot_;
  OdePlant plant_;
  RobotSensors sensors_;
  WalkingController controller_;
  std::deque<SensorTruth> truths_;  // the truth of each sample until it is published
};

}  // namespace biped::sim
