// The harsh profile's plant and sensor pieces (sil/ode/README.md, "Robot profiles"): the ground
// profile, the true link lengths and the payload's grasp in the bodies and hinges, the threshold
// contact switch and the touchdown vibration.
#include <gtest/gtest.h>

#include <cmath>

#include "gait_library.h"
#include "model/actuators.h"
#include "ode/ground_profile.h"
#include "ode/ode_plant.h"
#include "ode/ode_robot.h"
#include "ode/robot_measurement.h"
#include "sensors/harsh_sensors.h"
#include "sensors/robot_sensors.h"

namespace biped::sim {
namespace {

Vec7<double> fixedPointQ() { return Eigen::Map<const Vec7<double>>(gains::kGaits[0].fixed_point); }
Vec7<double> fixedPointQd() { return Eigen::Map<const Vec7<double>>(gains::kGaits[0].fixed_point + kNumCoords); }

// World distance between a hinge's anchors on its two bodies (0: the joint is where both bodies say).
double anchorGap(dJointID hinge) {
  dVector3 a1, a2;
  dJointGetHingeAnchor(hinge, a1);
  dJointGetHingeAnchor2(hinge, a2);
  return std::hypot(a1[0] - a2[0], a1[2] - a2[2]);
}

TEST(GroundProfile, FlatSlopeAndSteps) {
  const ode::GroundProfile flat;
  EXPECT_TRUE(flat.flat());
  EXPECT_EQ(flat.height(3.0), 0.0);
  EXPECT_EQ(flat.clearance(Vec2<double>(1.0, 0.25)), 0.25);

  PlantTruthErrors e;
  e.slope_rad = 2.0 * M_PI / 180;
  const ode::GroundProfile slope(e);
  EXPECT_FALSE(slope.flat());
  EXPECT_NEAR(slope.height(1.0), std::tan(e.slope_rad), 1e-15);
  EXPECT_EQ(slope.height(-0.4), 0.0);  // flat behind the first stance toe
  EXPECT_NEAR(slope.normal(1.0)[0], -std::sin(e.slope_rad), 1e-15);
  EXPECT_NEAR(slope.tangent(1.0)[1], std::sin(e.slope_rad), 1e-15);
  EXPECT_NEAR(slope.clearance(Vec2<double>(1.0, std::tan(e.slope_rad) + 0.1)), 0.1 * std::cos(e.slope_rad), 1e-12);

  PlantTruthErrors s;
  s.step_every_m = 1.0;
  s.step_ramp_m = 0.02;
  s.segment_height_m[1] = 0.01;
  s.segment_height_m[2] = 0.0;
  const ode::GroundProfile steps(s);
  EXPECT_EQ(steps.height(0.5), 0.0);
  EXPECT_NEAR(steps.height(1.01), 0.005, 1e-12);  // half way up the ramp
  EXPECT_NEAR(steps.slope(1.01), 0.5, 1e-12);
  EXPECT_EQ(steps.height(1.5), 0.01);
  EXPECT_EQ(steps.slope(1.5), 0.0);
  EXPECT_EQ(steps.height(2.5), 0.0);
}

TEST(HarshBodies, TrueLinkLengthsKeepEveryHingeTogether) {
  PlantTruthErrors e;
  e.femur_length_delta_m[kLeftLeg] = 0.001;
  e.tibia_length_delta_m[kLeftLeg] = -0.0008;
  e.femur_length_delta_m[kRightLeg] = -0.0006;
  e.tibia_length_delta_m[kRightLeg] = 0.0009;
  for (Leg stance : {kLeftLeg, kRightLeg}) {
    ode::OdeRobot robot(e);
    robot.place(fixedPointQ(), fixedPointQd(), stance, 0.0, 0.0);
    for (int p = 0; p < kNumPhysicalJoints; ++p) EXPECT_LT(anchorGap(robot.hinge(p)), 1e-12) << p;
    const Vec2<double> toe = ode::toePosition(robot, stance);
    EXPECT_NEAR(toe[0], 0.0, 1e-12);
    EXPECT_NEAR(toe[1], 0.0, 1e-12);
    // Knee to toe: the true tibia length, hip to knee the true femur's.
    for (Leg leg : {kLeftLeg, kRightLeg}) {
      dVector3 knee;
      dJointGetHingeAnchor(robot.hinge(leg == kLeftLeg ? kLeftKneeJoint : kRightKneeJoint), knee);
      const Vec2<double> t = ode::toePosition(robot, leg), hip = ode::hipPosition(robot);
      EXPECT_NEAR(std::hypot(t[0] - knee[0], t[1] - knee[2]), params::kTibiaBody.length_m + e.tibia_length_delta_m[leg],
                  1e-12);
      EXPECT_NEAR(std::hypot(hip[0] - knee[0], hip[1] - knee[2]),
                  params::kFemurBody.length_m + e.femur_length_delta_m[leg], 1e-12);
    }
    // The model's (exact) joint angles are read back: the geometry changes bodies, not angles.
    Vec7<double> q, qd;
    ode::modelState(robot, stance, q, qd);
    EXPECT_LT((q - fixedPointQ()).norm(), 1e-9);
  }
}

TEST(HarshBodies, ResetWithTrueLinkLengthsStandsOnBothToes) {
  PlantTruthErrors e;
  e.femur_length_delta_m[kRightLeg] = 0.001;  // the swing leg 2 mm long: its toe would be buried
  e.tibia_length_delta_m[kRightLeg] = 0.001;
  OdePlantOptions o;
  o.truth_errors = e;
  OdePlant plant(o, [](int, double) { return 0.0; });
  plant.reset(fixedPointQ(), fixedPointQd(), kLeftLeg);
  EXPECT_NEAR(plant.toePosition(kLeftLeg)[1], 0.0, 1e-12);
  EXPECT_NEAR(plant.toePosition(kRightLeg)[1], 0.0, 1e-12);
  Vec7<double> q, qd;
  plant.modelState(q, qd);
  for (int c = 0; c < kNumActuated; ++c) EXPECT_NEAR(q[c], fixedPointQ()[c], 1e-9);
  const double turned = q[kTorsoPitch] - fixedPointQ()[kTorsoPitch];
  EXPECT_GT(turned, 1e-3);  // about 2 mm over the step's 0.45 m
  EXPECT_LT(turned, 1e-2);
}

TEST(HarshBodies, PayloadOffTheHandPointWithItsOwnInertia) {
  PlantTruthErrors e;
  e.grasp_along_m = 0.03;
  e.grasp_across_m = -0.01;
  e.payload_inertia_per_kg_m2 = (0.1 * 0.1 + 0.08 * 0.08) / 12;
  ode::OdeRobot robot(e), point;
  for (ode::OdeRobot* r : {&robot, &point}) {
    r->setPayloadMass(0.3);
    r->place(fixedPointQ(), fixedPointQd(), kLeftLeg, 0.0, 0.0);
  }
  EXPECT_LT(anchorGap(robot.hinge(kElbowJoint)), 1e-12);
  dMass m, m0;
  dBodyGetMass(robot.body(ode::Part::kForearm), &m);
  dBodyGetMass(point.body(ode::Part::kForearm), &m0);
  EXPECT_EQ(m.mass, m0.mass);
  // The forearm's inertia plus both masses' about the common COM plus the payload's own.
  const double mf = params::kForearmBody.mass_kg,
               along = -params::kForearmBody.length_m + e.grasp_along_m + params::kForearmBody.com_from_proximal_m;
  EXPECT_NEAR(m.I[5],
              params::kForearmBody.inertia_kgm2 + mf * 0.3 / (mf + 0.3) * (along * along + 1e-4) +
                  0.3 * e.payload_inertia_per_kg_m2,
              1e-12);
  // The forearm body's COM: off the axis by the payload's share of the across offset.
  const double share = 0.3 / (params::kForearmBody.mass_kg + 0.3);
  dVector3 local;
  const dReal* com = dBodyGetPosition(robot.body(ode::Part::kForearm));
  const dReal* com0 = dBodyGetPosition(point.body(ode::Part::kForearm));
  dBodyGetPosRelPoint(point.body(ode::Part::kForearm), com[0], com[1], com[2], local);
  EXPECT_NEAR(local[0], share * e.grasp_across_m, 1e-12);
  EXPECT_NEAR(local[2], share * e.grasp_along_m, 1e-12);
  EXPECT_GT(std::hypot(com[0] - com0[0], com[2] - com0[2]), 0.0);
  // Changing the payload keeps the elbow together and the rigid motion.
  robot.setPayloadMass(0.1);
  EXPECT_LT(anchorGap(robot.hinge(kElbowJoint)), 1e-12);
  robot.setPayloadMass(0.0);
  EXPECT_LT(anchorGap(robot.hinge(kElbowJoint)), 1e-12);
}

TEST(HarshActuators, StribeckFrictionAndTheTorqueSpeedLine) {
  OdePlantOptions o;
  OdePlant rigid(o, nullptr);
  PlantTruthErrors& e = o.truth_errors;
  e.friction_scale[0] = 1.2;
  e.breakaway_ratio[0] = 1.5;
  e.stribeck_velocity_radps[0] = 0.05;
  e.no_load_speed_radps[0] = 8.0;
  OdePlant harsh(o, nullptr);
  const ActuatorParameters& a = params::kLegActuator;
  // Without the group: the fit's own form, the command as it is.
  EXPECT_EQ(rigid.friction(0, 0.3), jointFriction<double>(a, 0.3));
  EXPECT_EQ(rigid.motorTorque(0, 140.0, 7.0), 140.0);
  // Stiction: above Coulomb near rest, Coulomb (plus viscous) once past the Stribeck velocity.
  const double near_rest = harsh.friction(0, 0.05), moving = harsh.friction(0, 1.0);
  EXPECT_NEAR(near_rest, 1.2 * (a.coulomb_Nm * (1 + 0.5 * std::exp(-1.0)) * std::tanh(5.0) + a.viscous_Nms * 0.05),
              1e-12);
  EXPECT_GT(near_rest, 1.2 * a.coulomb_Nm);
  EXPECT_NEAR(moving, 1.2 * (a.coulomb_Nm + a.viscous_Nms), 1e-9);
  EXPECT_EQ(harsh.friction(0, -0.2), -harsh.friction(0, 0.2));
  // Driving along the rate: at most 150 N m x (1 - 4 / 8); braking is not limited.
  EXPECT_DOUBLE_EQ(harsh.motorTorque(0, 140.0, 4.0), 75.0);
  EXPECT_DOUBLE_EQ(harsh.motorTorque(0, -140.0, -4.0), -75.0);
  EXPECT_EQ(harsh.motorTorque(0, 140.0, -4.0), 140.0);
  EXPECT_EQ(harsh.motorTorque(0, 50.0, 4.0), 50.0);
  EXPECT_EQ(harsh.motorTorque(0, 140.0, 9.0), 0.0);
}

TEST(HarshActuators, CompliantGearsHoldInFreeFallAndWindToTheCommand) {
  OdePlantOptions o;
  o.initial_toe_height_m = 0.5;
  o.min_hip_height_m = -1e9;
  o.max_torso_pitch_rad = 1e9;
  for (int p = 0; p < kNumPhysicalJoints; ++p) {
    o.truth_errors.gear_stiffness_Nm_per_rad[p] = 2e4;
    o.truth_errors.gear_damping_Nms[p] = 20.0;
    o.truth_errors.backlash_rad[p] = 0.003;
  }
  OdePlant plant(o, nullptr);
  plant.reset(fixedPointQ(), Vec7<double>::Zero(), kLeftLeg);
  MotorCommand none{};
  for (int i = 0; i < 50; ++i) plant.advanceHeld(none, 1e-3);  // free fall: nothing to wind the springs
  EXPECT_FALSE(plant.failure().failed) << plant.failure().reason;
  Vec7<double> q, qd;
  plant.modelState(q, qd);
  for (int c = 0; c < kNumActuated; ++c) EXPECT_NEAR(q[c], fixedPointQ()[c], 1e-9) << c;
  // A command at reset winds the spring past its backlash to that torque.
  OdePlant wound(o, nullptr);
  wound.reset(fixedPointQ(), Vec7<double>::Zero(), kLeftLeg);
  MotorCommand knee{};
  knee.torque[kLeftKneeJoint] = 40.0;
  wound.advanceHeld(knee, 1e-3);
  const double gap = wound.robot().rotorAngle(kLeftKneeJoint) - ode::jointAngle(wound.robot(), kLeftKneeJoint);
  EXPECT_NEAR(gap, 40.0 / 2e4 + 0.0015, 2e-4);  // less the first millisecond's motion
}

TEST(HarshSensors, EncoderOffsetsAreAddedToTheAngles) {
  SensorSettings s;
  for (int j = 0; j < 6; ++j) s.encoder_offset_rad[j] = 1e-3 * (j - 2.5);
  RobotSensors sensors(s, 1000.0, 3);
  SensorTruth t;
  for (int j = 0; j < 6; ++j) t.joint_position[j] = 0.1 * j;
  const SensedState out = sensors.sample(t);
  for (int j = 0; j < 6; ++j) EXPECT_DOUBLE_EQ(out.joint_position[j], 0.1 * j + s.encoder_offset_rad[j]);
}

TEST(HarshSensors, ThresholdLagAndMissedTouchdowns) {
  ThresholdContact sw(30.0, 3e-3, 0.0, 1);
  double t = 0.0;
  auto tick = [&](double force) {
    const bool out = sw.read(force > 0, force, t);
    t += 1e-3;
    return out;
  };
  EXPECT_FALSE(tick(0));
  EXPECT_FALSE(tick(20));                                    // in contact, below the threshold
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(tick(200)) << i;  // above it, read 3 ms late
  EXPECT_TRUE(tick(200));
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(tick(0)) << i;
  EXPECT_FALSE(tick(0));
  // Always missed: never closes at a touchdown, for any force; never missed with p = 0 (above).
  ThresholdContact missing(30.0, 0.0, 1.0, 2);
  EXPECT_FALSE(missing.read(false, 0.0, 0.0));
  for (int i = 1; i < 10; ++i) EXPECT_FALSE(missing.read(true, 300.0, 1e-3 * i));
  // Off (all zero): the exact contact.
  ThresholdContact off(0.0, 0.0, 0.0, 3);
  EXPECT_TRUE(off.read(true, 0.0, 0.0));
  EXPECT_FALSE(off.read(false, 100.0, 1e-3));
  // About 2 % of touchdowns missed.
  ThresholdContact rare(30.0, 0.0, 0.02, 4);
  int missed = 0;
  for (int k = 0; k < 5000; ++k) {
    missed += rare.read(true, 300.0, 2.0 * k) ? 0 : 1;
    rare.read(false, 0.0, 2.0 * k + 1.0);
  }
  EXPECT_NEAR(missed / 5000.0, 0.02, 0.006);
}

// A foot loaded at power-on has had no touchdown to miss: its switch reads closed even when every
// touchdown is missed (before: open from power-on, both switches open, and the SIL's start fell
// under the safe damping waiting for an arming). Its next closing is a touchdown again.
TEST(HarshSensors, AFootLoadedAtPowerOnReadsClosed) {
  ThresholdContact missing(30.0, 0.0, 1.0, 5);
  EXPECT_FALSE(missing.read(true, 10.0, 0.0));  // on the ground, the load still below the threshold
  for (int i = 1; i < 10; ++i) EXPECT_TRUE(missing.read(true, 300.0, 1e-3 * i)) << i;
  EXPECT_FALSE(missing.read(false, 0.0, 0.011));
  EXPECT_FALSE(missing.read(true, 300.0, 0.012));  // a touchdown: missed
}

TEST(HarshSensors, TouchdownVibrationDecays) {
  ImpactVibration v(0.3, 8.0, 100.0, 0.01, 5);
  double g, a[2];
  v.at(0.5, g, a);
  EXPECT_EQ(g, 0.0);  // before any touchdown
  v.touchdown(1.0);
  double peak_early = 0, peak_late = 0;
  for (int i = 0; i < 200; ++i) {
    const double t = 1.0 + 1e-4 * i;
    v.at(t, g, a);
    EXPECT_LE(std::abs(g), 0.3);
    EXPECT_LE(std::abs(a[0]), 8.0);
    (i < 100 ? peak_early : peak_late) = std::max(i < 100 ? peak_early : peak_late, std::abs(g));
  }
  EXPECT_GT(peak_early, 0.1);
  EXPECT_LT(peak_late, peak_early * std::exp(-0.5));  // 10 ms later: below e^-1 of the start, with margin
}

}  // namespace
}  // namespace biped::sim
