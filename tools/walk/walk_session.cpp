#include "walk/walk_session.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <ostream>
#include <stdexcept>

#include "commander/firmware_core.h"
#include "commander/robot_file.h"
#include "common/json_writer.h"
#include "control/hzd_control_law.h"
#include "control/phase.h"
#include "estimation/finite_difference_velocity.h"
#include "ode/ode_plant.h"
#include "ode/sensor_truth_source.h"
#include "reference/reference_plant.h"
#include "sensors/robot_sensors.h"
#include "step_report_json.h"
#include "walking/walking_controller.h"

namespace biped::walk {

namespace {

constexpr int kMaxArmWaitTicks = 2000;  // 2 s of a robot that never touches the ground

void writeTraceRow(std::ostream& out, double time, const WalkingController::Tick& t, const Supervisor& sup) {
  const EstimatorBank& bank = sup.bank();
  out << time << ',' << t.step << ',' << t.active_index << ',' << stanceLegAngle<double>(t.q) << ',' << bank.count();
  for (int i = 0; i < bank.count(); ++i)
    out << ',' << bank.candidate(i) << ',' << bank.errorNorm(i) << ',' << bank.monitoring(i);
  out << '\n';
}

}  // namespace

WalkResult runWalk(const GaitParameters* library, int count, const WalkOptions& o, std::ostream* trace) {
  const auto start = std::chrono::steady_clock::now();
  WalkResult result;
  result.plant = o.plant;
  plant::ReferencePlantOptions popt;
  if (o.plant_dt_s > 0.0) popt.dt_s = o.plant_dt_s;
  popt.friction_mu = o.friction_mu;
  plant::ReferencePlant reference(popt, o.payload);
  sim::OdePlantOptions oopt;
  if (o.plant_dt_s > 0.0) oopt.dt_s = o.plant_dt_s;
  oopt.friction_mu = o.friction_mu;
  oopt.truth_errors = o.robot.truth;  // the robot as it is (all 1 for the ideal profile)
  const bool pushed = o.push.push_start_s >= 0.0 || o.push_at_step >= 1;
  if (o.push_at_step < 1) oopt.disturbances = o.push;  // at a set time (or none)
  const plant::PayloadSchedule schedule = o.payload;
  std::unique_ptr<sim::OdePlant> ode;
  if (o.plant == "ode")
    ode = std::make_unique<sim::OdePlant>(oopt, [schedule](int k, double t) { return schedule.massAt(k, t); });
  sim::Plant& plant = ode ? static_cast<sim::Plant&>(*ode) : reference;
  if (!ode && !o.robot.ideal())
    throw std::invalid_argument("runWalk: robot profiles other than ideal need the ODE plant");
  // The robot's sensors, as sil-plant applies them, stamped as the bus stamps them (utime in
  // integer microseconds from 1): the firmware's WalkingController estimates its state from them
  // with the same time steps in both harnesses.
  sim::RobotSensors sensors(o.robot.sensors, o.rate_hz, o.robot.sensor_seed);
  auto sensed = [&]() {
    if (!ode) return plant.sense();
    SensedState s = sensors.sample(sim::sensorTruth(*ode));
    s.time_s = static_cast<double>(std::llround(plant.time() * 1e6) + 1) * 1e-6;
    return s;
  };
  if (o.speed_library && o.mode != ControlMode::kFirmware)
    throw std::invalid_argument("runWalk: a speed library needs firmware control");
  // The walk starts on the orbit of the first step's gait; with a speed library, of the designed
  // speed nearest the first command (a blend's fixed point is not exactly on the ground).
  GaitParameters step_gait = library[o.controller];  // the gait of the plant's current step
  if (o.speed_library)
    step_gait = o.speed_library->rows[nearestSpeedRow(*o.speed_library, o.speed.speedAtStep(0))][o.controller];
  plant.reset(Eigen::Map<const Vec7<double>>(step_gait.fixed_point),
              Eigen::Map<const Vec7<double>>(step_gait.fixed_point + 7), kLeftLeg);

  int step_controller = o.controller;  // the controller active during the plant's current step
  double step_speed = 0.0;             // that gait's speed: the firmware's first tick and each touchdown set both
  if (pushed && !ode) throw std::invalid_argument("runWalk: a push needs the ODE plant");
  plant.onStep([&](const sim::StepRecord& r) {
    result.steps.push_back(sim::stepReport(r, step_gait, step_controller));
    result.steps.back().gait_speed_mps = step_speed;
    if (o.push_at_step >= 1 && r.k == o.push_at_step - 1) {  // step push_at_step starts now
      sim::PlantDisturbances d = o.push;
      d.push_start_s = r.start_time_s + r.duration_s * (1.0 + o.push_phase);
      ode->setDisturbances(d);
      result.push_start_s = d.push_start_s;
    }
  });

  const double tick = 1.0 / o.rate_hz;
  if (trace)
    *trace << "time_s,step,controller,theta_rad,estimators,then per estimator: mass_kg,error_norm,monitoring\n";
  if (o.mode == ControlMode::kIdeal) {
    const plant::ModelTorqueLaw law = [&](const Vec7<double>& q, const Vec7<double>& qd) {
      return hzdControl(library[step_controller], q, qd).u;
    };
    while (reference.stepsCompleted() < o.steps && !reference.failure().failed) reference.advance(law, tick);
  } else {
    SupervisorConfig sup = o.supervisor;
    if (sup.mode == SupervisorMode::kOff) sup.fixed_controller = o.controller;
    if (o.robot_identity) applyRobotIdentity(*o.robot_identity, sup);
    // The firmware's sensor latency is its own setting (--firmware-latency-ticks, default 1: the
    // robot's computer as designed), not the plant's: a real firmware is not told its robot's.
    EstimationSettings estimation = o.estimation;
    if (o.robot_identity) applyRobotIdentity(*o.robot_identity, estimation);
    WalkingController controller(library, count, sup, o.controller, kLeftLeg, TouchdownSettings{}, estimation);
    controller.setRobot(o.robot_identity);
    controller.setSpeedLibrary(o.speed_library);
    controller.setSpeedRegulator(o.speed_regulator);
    auto record_window = [&](const WalkingController::Tick& t) {
      const WindowReport& w = controller.supervisor().lastWindow();
      const int k = t.step - 1;
      if (k < 0 || k >= static_cast<int>(result.steps.size()) || w.step != k || w.count == 0) return;
      StepReport& s = result.steps[k];
      s.p_hat_kg = w.p_hat_kg;
      s.at_edge = w.at_edge;
      s.estimator_set_kg.assign(w.candidates_kg.begin(), w.candidates_kg.begin() + w.count);
      s.monitoring.assign(w.monitoring.begin(), w.monitoring.begin() + w.count);
    };
    // Armed as the firmware core arms (commander/firmware_core.cpp, --arm-at-start): not before the
    // estimate has an absolute pitch reference (harsh switches that lag read open at first); until
    // then the estimate only follows the robot and the core's safe output, damping, is applied.
    const double damping = FirmwareConfig{}.damping_Nms;
    FiniteDifferenceVelocity differenced;  // what the LCM receiver fills in for an encoder-only state
    bool armed = false;
    int waited = 0;
    while (plant.stepsCompleted() < o.steps && !plant.failure().failed) {
      const SensedState raw = sensed();
      if (!armed) {
        const Leg stance = armingStance(raw);
        armed = controller.estimator().hasPitchReference(raw, stance);
        if (!armed) {
          if (++waited > kMaxArmWaitTicks)
            throw std::runtime_error("runWalk: no absolute pitch reference to arm on (both switches open)");
          controller.observe(raw);
          double rate[kNumPhysicalJoints];
          for (int j = 0; j < kNumPhysicalJoints; ++j) rate[j] = raw.joint_velocity[j];
          if (!raw.has_joint_velocity) {
            const std::int64_t utime = std::llround(raw.time_s * 1e6);
            differenced.differentiate(raw.joint_position, utime, rate);
            differenced.commit(raw.joint_position, utime);
          }
          MotorCommand safe{};
          for (int j = 0; j < kNumPhysicalJoints; ++j) safe.torque[j] = -damping * rate[j];
          plant.advanceHeld(safe, tick);
          continue;
        }
        if (stance != controller.stance()) controller.restart(o.controller, stance);
      }
      // The plant counts a touchdown when it happens, the firmware a few ticks later: by then the
      // command is already the next step's.
      if (o.speed_library) controller.commandSpeed(o.speed.speedAtStep(plant.stepsCompleted()));
      const WalkingController::Tick t = controller.tick(raw);
      if (t.touchdown) record_window(t);
      if (trace) writeTraceRow(*trace, plant.time(), t, controller.supervisor());
      if (o.on_tick) o.on_tick(t, controller);
      step_controller = t.active_index;
      if (t.touchdown || t.step == 0) {  // the gait changes only when a step starts
        step_gait = controller.activeGait();
        step_speed = t.gait_speed_mps;
      }
      plant.advanceHeld(t.command, tick);
    }
    result.robot_mismatch = controller.robotMismatch();
    // The last touchdown: the firmware may see it a few ticks late (sensor latency, a switch that
    // bounces), so the plant walks on until it does.
    for (int extra = 0; extra < 20 && !plant.failure().failed; ++extra) {
      const WalkingController::Tick t = controller.tick(sensed());
      if (t.touchdown) {
        record_window(t);
        break;
      }
      plant.advanceHeld(t.command, tick);
    }
  }
  if (o.push_at_step < 1 && o.push.push_start_s >= 0.0 && plant.time() > o.push.push_start_s)
    result.push_start_s = o.push.push_start_s;
  result.steps_completed = plant.stepsCompleted();
  result.fell = plant.failure().failed;
  result.fall_reason = plant.failure().reason;
  result.fall_time_s = plant.failure().time_s;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

double steadyEnergyPerStep(const WalkResult& r, int window) {
  const int n = static_cast<int>(r.steps.size());
  if (n == 0) return 0.0;
  const int from = std::max(0, n - window);
  double e = 0.0;
  for (int i = from; i < n; ++i) e += r.steps[i].energy_J;
  return e / (n - from);
}

void writeWalkJson(std::ostream& out, const WalkOptions& o, const WalkResult& r) {
  out << "{\n  \"plant\": " << json::quoted(r.plant) << ",\n"
      << "  \"payload_kg\": " << json::number(o.payload.massAtStep(0)) << ",\n"
      << "  \"payload_schedule\": " << json::quoted(o.payload.describe()) << ",\n"
      << "  \"supervisor\": " << json::quoted(supervisorModeName(o.supervisor.mode)) << ",\n"
      << (o.speed_library ? "  \"speed_schedule\": " + json::quoted(o.speed.describe()) +
                                ",\n  \"speed_regulator\": " + (o.speed_regulator.enabled ? "true" : "false") + ",\n"
                          : std::string())
      << "  \"robot\": " << sim::robotProfileJson(o.robot) << ",\n";
  if (o.robot_identity)
    out << "  \"robot_file_hash\": " << json::quoted(hexHash(o.robot_identity->file_hash))
        << ",\n  \"robot_file_mismatch\": " << (r.robot_mismatch ? "true" : "false") << ",\n";
  if (o.push_at_step >= 1 || o.push.push_start_s >= 0.0)  // only with a push: the JSON without stays as it was
    out << "  \"push\": {\"at_step\": " << (o.push_at_step >= 1 ? std::to_string(o.push_at_step) : "null")
        << ", \"phase\": " << (o.push_at_step >= 1 ? json::number(o.push_phase) : "null")
        << ", \"force_N\": " << json::number(o.push.push_force_N)
        << ", \"duration_s\": " << json::number(o.push.push_duration_s)
        << ", \"impulse_Ns\": " << json::number(o.push.push_force_N * o.push.push_duration_s)
        << ", \"start_s\": " << (r.push_start_s >= 0.0 ? json::number(r.push_start_s) : "null") << "},\n";
  out << "  \"control_mode\": " << json::quoted(o.mode == ControlMode::kIdeal ? "ideal" : "firmware") << ",\n"
      << "  \"rate_hz\": " << json::number(o.rate_hz) << ",\n"
      << "  \"steps_requested\": " << o.steps << ",\n"
      << "  \"steps_completed\": " << r.steps_completed << ",\n"
      << "  \"fell\": " << (r.fell ? "true" : "false") << ",\n"
      << "  \"fall_reason\": " << (r.fell ? json::quoted(r.fall_reason) : "null") << ",\n"
      << "  \"steady_energy_per_step_J\": " << json::number(steadyEnergyPerStep(r)) << ",\n"
      << "  \"wall_seconds\": " << json::number(r.wall_seconds) << ",\n";
  sim::writeStepsJson(out, r.steps);
  out << "\n}\n";
}

}  // namespace biped::walk
