// The ODE software-in-the-loop plant against the model: placement and sensing, the initial
// accelerations under each joint torque (signs), passive energy conservation in flight, the
// contact impact against the rigid impact map, and walking with the firmware controller.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>
#include <vector>

#include <Eigen/Cholesky>

#include "estimation/stance_tracker.h"
#include "walking/walking_controller.h"
#include "gait_library.h"
#include "model/model.h"
#include "ode/ode_plant.h"
#include "ode/robot_measurement.h"

namespace biped::sim {
namespace {

Vec7<double> fixedPointQ(int r = 0) { return Eigen::Map<const Vec7<double>>(gains::kGaits[r].fixed_point); }
Vec7<double> fixedPointQd(int r = 0) { return Eigen::Map<const Vec7<double>>(gains::kGaits[r].fixed_point + kNumCoords); }

PayloadAtStep constantPayload(double kg) {
  return [kg](int, double) { return kg; };
}

// Limits that never trigger, for the flight tests.
OdePlantOptions inFlight(double toe_height_m) {
  OdePlantOptions o;
  o.initial_toe_height_m = toe_height_m;
  o.min_hip_height_m = -std::numeric_limits<double>::infinity();
  o.max_torso_pitch_rad = std::numeric_limits<double>::infinity();
  o.max_stance_slip_m = std::numeric_limits<double>::infinity();
  return o;
}

void senseModel(const OdePlant& plant, Leg stance, Vec7<double>& q, Vec7<double>& qd) {
  const StanceTracker tracker(stance);
  tracker.toModel(plant.sense(), q, qd);
}

TEST(OdePlant, ResetThenSenseReturnsTheModelState) {
  Vec7<double> q_other;
  q_other << 0.4, 0.9, -0.7, 1.3, 0.6, -1.1, -0.3;
  Vec7<double> qd_other;
  qd_other << -1.0, 2.0, 3.0, -4.0, 0.5, -2.5, 0.7;
  for (double payload : {0.0, 0.3}) {
    for (Leg stance : {kLeftLeg, kRightLeg}) {
      for (int which = 0; which < 2; ++which) {
        const Vec7<double> q = which == 0 ? fixedPointQ() : q_other;
        const Vec7<double> qd = which == 0 ? fixedPointQd() : qd_other;
        OdePlant plant(OdePlantOptions{}, constantPayload(payload));
        plant.reset(q, qd, stance);
        const SensedState s = plant.sense();
        for (int c = 0; c < kNumActuated; ++c) {
          EXPECT_NEAR(s.joint_position[physicalIndex(c, stance)], q[c], 1e-9) << "coordinate " << c;
          EXPECT_NEAR(s.joint_velocity[physicalIndex(c, stance)], qd[c], 1e-9) << "coordinate " << c;
        }
        EXPECT_NEAR(s.torso_pitch, q[kTorsoPitch], 1e-9);
        EXPECT_NEAR(s.torso_pitch_rate, qd[kTorsoPitch], 1e-9);
        EXPECT_DOUBLE_EQ(s.time_s, 0.0);
        EXPECT_TRUE(s.foot_contact[stance]);
        EXPECT_NEAR(plant.toePosition(stance)[0], 0.0, 1e-12);
        EXPECT_NEAR(plant.toePosition(stance)[1], 0.0, 1e-12);
        // Every point where the model puts it.
        const LinkTrig<double> t(q, qd);
        const Vec2<double> hip = pointPosition<double>(pinned::kHip, t);
        const Vec2<double> swing = pointPosition<double>(pinned::kSwingToe, t);
        EXPECT_NEAR((plant.hipPosition() - hip).norm(), 0.0, 1e-12);
        EXPECT_NEAR((plant.toePosition(otherLeg(stance)) - swing).norm(), 0.0, 1e-12);
        // And the energy the model gives (the payload body's tiny inertia is taken off the forearm).
        const double p_body = plant.payloadBodyMass();
        EXPECT_NEAR(plant.mechanicalEnergy(), kineticEnergy<double>(q, qd, p_body) + potentialEnergy<double>(q, p_body),
                    1e-9);
        EXPECT_DOUBLE_EQ(plant.currentPayload(), payload);
      }
    }
  }
}

// At rest in flight, one substep's change of the joint rates is the model's acceleration under
// the torque (no velocity terms, no contact): M_e qdd_e + h_e = B u, the extended model. Fails if
// a torque sign, a joint sign or a parameter differs. The tolerance is ODE's joint softness: the
// solver adds CFM/h = 1e-10 / h to the constraint matrix, which moves the accelerations by
// ~4e-6 of their size at h = 0.1 ms (with a joint CFM of 1e-14 the agreement is 6e-8).
TEST(OdePlant, InitialAccelerationsMatchTheFlightModel) {
  const Vec7<double> q = fixedPointQ();
  const double payload = 0.25;
  for (Leg stance : {kLeftLeg, kRightLeg}) {
    for (int j = 0; j < kNumActuated; ++j) {
      OdePlant plant(inFlight(1.0), constantPayload(payload));
      plant.reset(q, Vec7<double>::Zero(), stance);
      const double u = j < 4 ? 20.0 : 5.0;
      MotorCommand cmd;
      cmd.torque[physicalIndex(j, stance)] = u;
      const double h = plant.options().dt_s;
      plant.advanceHeld(cmd, h);
      ASSERT_FALSE(plant.failure().failed) << plant.failure().reason;
      Vec7<double> q1, qd1;
      senseModel(plant, stance, q1, qd1);
      const Vec7<double> qdd_ode = qd1 / h;

      const LinkTrig<double> t(q, Vec7<double>::Zero());
      const ExtendedTerms<double> e = computeExtendedTerms<double>(t, payload);
      Vec9<double> bu = Vec9<double>::Zero();
      bu[j] = u;
      const Vec9<double> qdd_model = e.M.llt().solve(bu - e.h);
      const double scale = qdd_model.head<7>().cwiseAbs().maxCoeff();
      for (int c = 0; c < kNumCoords; ++c)
        EXPECT_NEAR(qdd_ode[c], qdd_model[c], 1e-5 * scale) << "torque at coordinate " << j << ", qdd " << c;
    }
  }
}

// Without joint friction, the bodies and the rotors (implicit hinge-motor rows) keep T + V; with
// the nominal friction, T + V falls by the friction's work (integrated here from the joint rates).
TEST(OdePlant, PassiveFlightConservesEnergy) {
  OdePlantOptions frictionless = inFlight(1.0);
  for (double& f : frictionless.truth_errors.friction_scale) f = 0.0;
  OdePlant plant(frictionless, constantPayload(0.2));
  plant.reset(fixedPointQ(), fixedPointQd(), kLeftLeg);
  const double e0 = plant.mechanicalEnergy();
  double worst = 0.0;
  const MotorCommand zero;
  while (plant.time() < 0.3 - 1e-9) {
    plant.advanceHeld(zero, 1e-3);
    ASSERT_FALSE(plant.failure().failed) << plant.failure().reason;
    const SensedState s = plant.sense();
    ASSERT_FALSE(s.foot_contact[kLeftLeg] || s.foot_contact[kRightLeg]) << "contact at t = " << s.time_s;
    worst = std::max(worst, std::abs(plant.mechanicalEnergy() - e0));
  }
  std::printf("flight 0.3 s: E0 = %.6f J, worst |E - E0| = %.3e J (%.2e relative)\n", e0, worst, worst / std::abs(e0));
  EXPECT_LE(worst, 1e-3 * std::abs(e0));
  EXPECT_EQ(plant.stepsCompleted(), 0);

  OdePlant with_friction(inFlight(1.0), constantPayload(0.2));
  with_friction.reset(fixedPointQ(), fixedPointQd(), kLeftLeg);
  double friction_work = 0.0;  // midpoint rule over 0.1 ms substeps
  while (with_friction.time() < 0.3 - 1e-9) {
    const SensedState before = with_friction.sense();
    with_friction.advanceHeld(zero, 1e-4);
    const SensedState after = with_friction.sense();
    for (int j = 0; j < kNumPhysicalJoints; ++j) {
      const double w = 0.5 * (before.joint_velocity[j] + after.joint_velocity[j]);
      friction_work += jointFriction<double>(actuatorOf(j), w) * w * 1e-4;
    }
  }
  const double lost = e0 - with_friction.mechanicalEnergy();
  std::printf("flight 0.3 s with nominal friction: lost %.4f J, friction work %.4f J\n", lost, friction_work);
  EXPECT_GT(lost, 0.0);
  // The frictionless run's drift (ODE's integration) bounds what else can differ.
  EXPECT_NEAR(lost, friction_work, 0.02 * friction_work + worst);
}

struct WalkRun {
  bool fell = false;
  std::string reason;
  int controller_steps = 0;
  double wall_s = 0.0;
};

WalkRun walk(OdePlant& plant, int steps, int controller = 0) {
  SupervisorConfig cfg;
  cfg.mode = SupervisorMode::kOff;
  cfg.fixed_controller = controller;
  WalkingController ctrl(gains::kGaits, gains::kGaitCount, cfg, controller);
  plant.reset(fixedPointQ(controller), fixedPointQd(controller), kLeftLeg);
  const auto start = std::chrono::steady_clock::now();
  const double time_limit = 2.0 * steps * gains::kGaits[controller].step_duration_s + 1.0;
  while (plant.stepsCompleted() < steps && !plant.failure().failed && plant.time() < time_limit) {
    const WalkingController::Tick t = ctrl.tick(plant.sense());
    plant.advanceHeld(t.command, 1e-3);
  }
  WalkRun r;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.fell = plant.failure().failed;
  r.reason = plant.failure().reason;
  r.controller_steps = ctrl.tick(plant.sense()).step;  // sees the last touchdown
  return r;
}

TEST(OdePlant, WalksWithTheFirmwareController) {
  OdePlant plant(OdePlantOptions{}, constantPayload(0.0));
  const int kSteps = 20;
  const WalkRun r = walk(plant, kSteps);
  ASSERT_FALSE(r.fell) << r.reason << " at t = " << plant.failure().time_s << " s, step " << plant.stepsCompleted();
  ASSERT_EQ(plant.stepsCompleted(), kSteps);
  EXPECT_EQ(r.controller_steps, kSteps);  // the firmware saw the same touchdowns

  const auto& steps = plant.steps();
  double length = 0.0, duration = 0.0, energy = 0.0, min_fz = 1e300, max_ratio = 0.0, clearance = 1e300;
  const int window = 5;
  for (int k = kSteps - window; k < kSteps; ++k) {
    length += steps[k].length_m / window;
    duration += steps[k].duration_s / window;
    energy += steps[k].energy_J / window;
    min_fz = std::min(min_fz, steps[k].min_normal_force_N);
    max_ratio = std::max(max_ratio, steps[k].max_friction_ratio);
    clearance = std::min(clearance, steps[k].min_swing_clearance_m);
  }
  for (const StepRecord& s : steps)
    std::printf("step %2d: t0 %.4f s, T %.4f s, L %.4f m, E %.3f J, min Fz %.1f N, max |Fx|/Fz %.3f, impact %.3f, "
                "clearance %.4f m, max |u| %.1f N m\n",
                s.k, s.start_time_s, s.duration_s, s.length_m, s.energy_J, s.min_normal_force_N, s.max_friction_ratio,
                s.impact_friction_ratio, s.min_swing_clearance_m, s.max_abs_torque_Nm);
  Eigen::Matrix<double, 14, 1> x, star;
  x << steps.back().q_post, steps.back().qd_post;
  star << fixedPointQ(), fixedPointQd();
  std::printf("steady (last %d steps): length %.4f m, duration %.4f s (table %.4f s), energy %.3f J/step, "
              "min Fz %.1f N, max friction %.3f, min clearance %.4f m; |x_post - x*|/|x*| = %.4f; "
              "wall %.2f s for %.2f s simulated (%.3f s/s)\n",
              window, length, duration, gains::kGaits[0].step_duration_s, energy, min_fz, max_ratio, clearance,
              (x - star).norm() / star.norm(), r.wall_s, plant.time(), r.wall_s / plant.time());
  // The gait's own step: the old stance toe's distance behind the new one at the fixed point.
  const double table_length =
      -pointPosition<double>(pinned::kSwingToe, LinkTrig<double>(fixedPointQ(), Vec7<double>::Zero()))[0];
  EXPECT_NEAR(length, table_length, 2e-3 * table_length);
  EXPECT_NEAR(duration, gains::kGaits[0].step_duration_s, 2e-3 * gains::kGaits[0].step_duration_s);
  EXPECT_GT(min_fz, 0.0);
  EXPECT_LT(max_ratio, plant.options().friction_mu);

  // The contact's impact is the rigid, inelastic impact map of the model: compare the last
  // touchdown with the map applied to the pre-impact state. The ODE state is measured at the end
  // of the substep of the impact, up to one substep (dt_s) of motion after it.
  const ImpactResult<double> m = impactMap<double>(plant.preTouchdownQ(), plant.preTouchdownQd(), 0.0);
  const double q_err = (m.q_post - steps.back().q_post).cwiseAbs().maxCoeff();
  const double qd_err = (m.qd_post - steps.back().qd_post).cwiseAbs().maxCoeff();
  const double qd_max = m.qd_post.cwiseAbs().maxCoeff();
  std::printf("impact vs impact map: max |dq| %.2e rad, max |dqd| %.2e rad/s (|qd+| max %.2f), friction ratio "
              "ODE %.3f model %.3f\n",
              q_err, qd_err, qd_max, steps.back().impact_friction_ratio, m.friction_ratio);
  EXPECT_LT(q_err, 1.5 * plant.options().dt_s * qd_max);
  EXPECT_LT(qd_err, 0.005 * qd_max);
  EXPECT_NEAR(steps.back().impact_friction_ratio, m.friction_ratio, 0.01);
}

TEST(OdePlant, PayloadChangesWhenAStepStarts) {
  OdePlant plant(OdePlantOptions{}, [](int k, double) { return k < 2 ? 0.0 : 0.3; });
  std::vector<double> body_mass_at_step_start;
  plant.onStep([&](const StepRecord&) { body_mass_at_step_start.push_back(plant.payloadBodyMass()); });
  EXPECT_NEAR(plant.payloadBodyMass(), 0.0, 1e-5);
  const WalkRun r = walk(plant, 4);
  ASSERT_FALSE(r.fell) << r.reason;
  ASSERT_EQ(plant.stepsCompleted(), 4);
  EXPECT_EQ(plant.steps()[1].payload_kg, 0.0);
  EXPECT_EQ(plant.steps()[2].payload_kg, 0.3);
  ASSERT_EQ(body_mass_at_step_start.size(), 4u);
  EXPECT_NEAR(body_mass_at_step_start[0], 0.0, 1e-5);  // step 1 starts
  EXPECT_DOUBLE_EQ(body_mass_at_step_start[1], 0.3);    // step 2 starts
  EXPECT_DOUBLE_EQ(plant.currentPayload(), 0.3);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(plant.steps()[k].k, k);
}

// Mid-step: the payload joins the forearm moving with the hand, so no body's velocity jumps (the
// model state is the same before and after), and the walk goes on with the new mass.
TEST(OdePlant, PayloadChangesWithinAStep) {
  ode::OdeRobot robot;
  robot.place(fixedPointQ(), fixedPointQd(), kLeftLeg, 0.0, 0.0);
  Vec7<double> q0, qd0, q1, qd1;
  ode::modelState(robot, kLeftLeg, q0, qd0);
  robot.setPayloadMass(0.25);
  ode::modelState(robot, kLeftLeg, q1, qd1);
  EXPECT_LT((q1 - q0).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((qd1 - qd0).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_DOUBLE_EQ(robot.payloadBodyMass(), 0.25);

  constexpr double kAt = 0.3;  // s into step 1
  OdePlant plant(OdePlantOptions{}, [](int k, double t) { return k > 1 || (k == 1 && t >= kAt) ? 0.3 : 0.0; });
  double mass_before = -1.0, mass_after = -1.0;
  plant.onStep([&](const StepRecord& r) {
    if (r.k == 0) mass_before = plant.payloadBodyMass();  // step 1 has started: not yet
  });
  SupervisorConfig cfg;
  cfg.mode = SupervisorMode::kOff;
  WalkingController ctrl(gains::kGaits, gains::kGaitCount, cfg, 0);
  plant.reset(fixedPointQ(), fixedPointQd(), kLeftLeg);
  double step1_start = -1.0;
  while (plant.stepsCompleted() < 4 && !plant.failure().failed && plant.time() < 5.0) {
    if (plant.stepsCompleted() == 1 && step1_start < 0.0) step1_start = plant.time();
    if (plant.stepsCompleted() == 1 && mass_after < 0.0 && plant.payloadBodyMass() > 0.0) {
      EXPECT_NEAR(plant.time() - step1_start, kAt, 1.5e-3) << "changed within the tick after " << kAt << " s";
    }
    if (plant.payloadBodyMass() > 0.0) mass_after = plant.payloadBodyMass();
    plant.advanceHeld(ctrl.tick(plant.sense()).command, 1e-3);
  }
  ASSERT_FALSE(plant.failure().failed) << plant.failure().reason;
  EXPECT_EQ(mass_before, 0.0);
  EXPECT_DOUBLE_EQ(mass_after, 0.3);
  EXPECT_EQ(plant.steps()[0].payload_kg, 0.0);
  EXPECT_EQ(plant.steps()[1].payload_kg, 0.3);  // the payload at the step's end
}

// Each world has its own threading implementation, so worlds step in parallel threads. Before,
// two threads stepping their own worlds corrupted ODE's shared built-in job list and aborted
// within the first steps; here two walks of 8 steps (about 70,000 substeps each) run at once and
// each gives, to the bit, what the same walk gives alone.
TEST(OdePlant, WorldsStepInParallelThreads) {
  const int kSteps = 8;
  auto walkAlone = [&](int controller, double payload, std::vector<StepRecord>& out) {
    OdePlant plant(OdePlantOptions{}, constantPayload(payload));
    const WalkRun r = walk(plant, kSteps, controller);
    EXPECT_FALSE(r.fell) << r.reason;
    out = plant.steps();
  };
  std::vector<StepRecord> alone_a, alone_b, parallel_a, parallel_b;
  walkAlone(0, 0.0, alone_a);
  walkAlone(8, 0.4, alone_b);
  const auto start = std::chrono::steady_clock::now();
  std::thread a([&] { walkAlone(0, 0.0, parallel_a); });
  std::thread b([&] { walkAlone(8, 0.4, parallel_b); });
  a.join();
  b.join();
  std::printf("two ODE walks of %d steps in two threads: %.2f s wall\n", kSteps,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  ASSERT_EQ(parallel_a.size(), alone_a.size());
  ASSERT_EQ(parallel_b.size(), alone_b.size());
  for (std::size_t k = 0; k < alone_a.size(); ++k) {
    EXPECT_EQ(parallel_a[k].energy_J, alone_a[k].energy_J) << "step " << k;
    EXPECT_EQ(parallel_a[k].length_m, alone_a[k].length_m) << "step " << k;
  }
  for (std::size_t k = 0; k < alone_b.size(); ++k) {
    EXPECT_EQ(parallel_b[k].energy_J, alone_b[k].energy_J) << "step " << k;
    EXPECT_EQ(parallel_b[k].duration_s, alone_b[k].duration_s) << "step " << k;
  }
}

TEST(OdePlant, QuickStepWalksToo) {
  OdePlantOptions o;
  o.use_quickstep = true;
  OdePlant plant(o, constantPayload(0.0));
  const WalkRun r = walk(plant, 6);
  ASSERT_FALSE(r.fell) << r.reason;
  const StepRecord& last = plant.steps().back();
  std::printf("quickstep (%d iterations): step 6 length %.4f m, duration %.4f s, energy %.3f J; wall %.2f s for %.2f s\n",
              o.quickstep_iterations, last.length_m, last.duration_s, last.energy_J, r.wall_s, plant.time());
  EXPECT_NEAR(last.duration_s, gains::kGaits[0].step_duration_s, 0.1 * gains::kGaits[0].step_duration_s);
}

// The gait needs |f_x| / f_z up to ~0.35 at the stance toe and ~0.51 at impact. With mu = 0.35
// the toe slides a few millimetres each step with the friction force on the cone; with mu = 0.3
// it slides away.
TEST(OdePlant, CoulombFrictionLimitsTheStanceFoot) {
  {
    OdePlantOptions o;
    o.friction_mu = 0.35;
    OdePlant plant(o, constantPayload(0.0));
    const WalkRun r = walk(plant, 3);
    ASSERT_FALSE(r.fell) << r.reason;
    for (const StepRecord& s : plant.steps()) {
      EXPECT_LE(s.max_friction_ratio, 0.35 * (1 + 2e-3)) << "step " << s.k;
      EXPECT_GE(s.max_friction_ratio, 0.35 * (1 - 2e-3)) << "step " << s.k;  // it did slide
    }
  }
  OdePlantOptions o;
  o.friction_mu = 0.3;
  OdePlant plant(o, constantPayload(0.0));
  const WalkRun r = walk(plant, 3);
  ASSERT_TRUE(r.fell);
  EXPECT_NE(r.reason.find("slip"), std::string::npos) << r.reason;
  std::printf("mu 0.3: \"%s\" at %.3f s\n", r.reason.c_str(), plant.failure().time_s);
}

TEST(OdePlant, RejectsANonFiniteCommand) {
  OdePlant plant(OdePlantOptions{}, constantPayload(0.0));
  plant.reset(fixedPointQ(), fixedPointQd(), kLeftLeg);
  MotorCommand bad;
  bad.torque[kRightKneeJoint] = std::numeric_limits<double>::quiet_NaN();
  plant.advanceHeld(bad, 1e-3);
  EXPECT_TRUE(plant.failure().failed);
  EXPECT_EQ(plant.time(), 0.0);
}

TEST(OdePlant, FailsWhenItFalls) {
  OdePlant plant(OdePlantOptions{}, constantPayload(0.0));
  plant.reset(fixedPointQ(), fixedPointQd(), kLeftLeg);
  const MotorCommand limp;
  for (int i = 0; i < 3000 && !plant.failure().failed; ++i) plant.advanceHeld(limp, 1e-3);
  ASSERT_TRUE(plant.failure().failed);
  std::printf("limp robot: \"%s\" at %.3f s\n", plant.failure().reason.c_str(), plant.failure().time_s);
  const double t = plant.time();
  plant.advanceHeld(limp, 1e-3);
  EXPECT_EQ(plant.time(), t);  // no integration after a failure
  EXPECT_STREQ(plant.name(), "ode");
}

}  // namespace
}  // namespace biped::sim
