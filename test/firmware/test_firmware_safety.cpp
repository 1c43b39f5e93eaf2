// The safety state machine of docs/safety.md, state by state, without a network: waiting for an
// arm request, ramp-in, walking, every trip latching safe mode, safe output with fresh and stale
// states, re-arming, and counters that saturate instead of overflowing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "commander/firmware_core.h"
#include "control/phase.h"
#include "gait_library.h"

namespace biped {
namespace {

constexpr std::int64_t kMs = 1'000'000;

struct Rig {
  FirmwareConfig cfg;
  std::unique_ptr<FirmwareCore> core;
  ReceivedState s{};
  std::int64_t now = 1'000'000'000, seq = 0;

  explicit Rig(double ramp_ms = 50.0) {
    cfg.stale_ms = 20;
    cfg.ramp_ms = ramp_ms;
    core = std::make_unique<FirmwareCore>(gains::kGaits, gains::kGaitCount, cfg);
    const GaitParameters& g = gains::kGaits[0];
    const int order[6] = {kStanceHip, kStanceKnee, kSwingHip, kSwingKnee, kShoulder, kElbow};
    for (int j = 0; j < 6; ++j) {
      s.state.joint_position[j] = g.fixed_point[order[j]];
      s.state.joint_velocity[j] = g.fixed_point[7 + order[j]];
    }
    s.state.torso_pitch = g.fixed_point[kTorsoPitch];
    s.state.torso_pitch_rate = g.fixed_point[7 + kTorsoPitch];
    s.state.foot_contact[0] = true;
  }
  // One tick 1 ms later, with a fresh state (or none).
  FirmwareCore::Output tick(bool fresh = true) {
    now += kMs;
    if (fresh) {
      ++seq;
      s.seq = seq;
      s.utime = seq * 1000;
      s.state.time_s = static_cast<double>(s.utime) * 1e-6;
      s.received_ns = now;
    }
    return core->tick(fresh ? &s : nullptr, now);
  }
  void armAndWalk() {
    core->requestArm(now);
    while (tick().mode != FirmwareMode::kWalking) ASSERT_LT(seq, 1000);
  }
};

double norm(const MotorCommand& c) {
  double n = 0;
  for (double t : c.torque) n += t * t;
  return std::sqrt(n);
}

TEST(FirmwareSafety, WaitsForArmingWithDampingThenZeroTorqueWhenStale) {
  Rig r;
  for (int i = 0; i < 100; ++i) {
    const FirmwareCore::Output o = r.tick();
    ASSERT_EQ(o.mode, FirmwareMode::kWaiting);
    EXPECT_TRUE(o.damping);
    for (int j = 0; j < 6; ++j) EXPECT_DOUBLE_EQ(o.command.torque[j], -2.0 * r.s.state.joint_velocity[j]);
  }
  // Between fresh states (not yet stale) damping continues from the newest state.
  FirmwareCore::Output o = r.tick(false);
  EXPECT_TRUE(o.damping);
  EXPECT_GT(norm(o.command), 0.0);
  for (int i = 0; i < 25; ++i) o = r.tick(false);
  EXPECT_EQ(o.mode, FirmwareMode::kWaiting);
  EXPECT_FALSE(o.damping);
  EXPECT_EQ(norm(o.command), 0.0);  // stale: nothing known about the robot, zero torque
  EXPECT_EQ(r.core->safeModeEntries(), 0);
}

TEST(FirmwareSafety, ArmingRampsTheTorqueInOverRampMs) {
  Rig r;
  Rig ref(0.0);  // the same walk without a ramp
  r.tick();
  ref.tick();
  r.core->requestArm(r.now);
  ref.core->requestArm(ref.now);
  FirmwareCore::Output o = r.tick(), oref = ref.tick();
  EXPECT_EQ(o.mode, FirmwareMode::kRampIn);
  EXPECT_EQ(oref.mode, FirmwareMode::kWalking);
  EXPECT_EQ(norm(o.command), 0.0);  // the arming state itself: ramp at 0
  for (int i = 1; i <= 60; ++i) {
    o = r.tick();
    oref = ref.tick();
    const double scale = std::min(1.0, i / 50.0);
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(o.command.torque[j], scale * oref.command.torque[j], 1e-9) << i;
    if (i != 50) {
      EXPECT_EQ(o.mode, i < 50 ? FirmwareMode::kRampIn : FirmwareMode::kWalking) << i;
    }
  }
  EXPECT_EQ(r.core->armings(), 1);
}

TEST(FirmwareSafety, ArmRequestExpiresWhenNoFreshStateCame) {
  Rig r;
  r.tick();
  for (int i = 0; i < 30; ++i) r.tick(false);  // stale
  r.core->requestArm(r.now);
  for (int i = 0; i < 600; ++i) r.tick(false);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(r.tick().mode, FirmwareMode::kWaiting);
  EXPECT_EQ(r.core->armsExpired(), 1);
  EXPECT_EQ(r.core->armings(), 0);
}

TEST(FirmwareSafety, StaleStreamTripsAndLatchesUntilReArmed) {
  Rig r;
  r.armAndWalk();
  const std::int64_t last = r.now;
  FirmwareCore::Output o{};
  while ((o = r.tick(false)).mode == FirmwareMode::kWalking) ASSERT_LT(r.now - last, 100 * kMs);
  EXPECT_EQ(o.mode, FirmwareMode::kSafe);
  EXPECT_EQ(o.trip, Trip::kStale);
  EXPECT_NEAR(static_cast<double>(r.now - last) / kMs, 21.0, 1.01);
  EXPECT_EQ(norm(o.command), 0.0);
  // Fresh states again: still safe (latched), now with damping.
  for (int i = 0; i < 50; ++i) {
    o = r.tick();
    ASSERT_EQ(o.mode, FirmwareMode::kSafe);
    EXPECT_TRUE(o.damping);
  }
  EXPECT_EQ(r.core->trips(Trip::kStale), 1);
  EXPECT_EQ(r.core->lastTrip(), Trip::kStale);
  r.core->requestArm(r.now);
  EXPECT_EQ(r.tick().mode, FirmwareMode::kRampIn);
  EXPECT_EQ(r.core->walking().supervisor().step(), 0);  // the supervisor restarted its search
}

// first_trip (in the statistics) is the trip that latched safe mode first; later trips after a
// re-arming change last_trip only.
TEST(FirmwareSafety, FirstTripIsKeptAcrossLaterTrips) {
  Rig r;
  EXPECT_EQ(r.core->firstTrip(), Trip::kNone);
  EXPECT_EQ(r.core->firstTripSensorTime(), -1.0);
  r.armAndWalk();
  r.core->requestDisarm();
  EXPECT_EQ(r.tick().trip, Trip::kDisarm);
  const double disarm_time = r.core->firstTripSensorTime();
  EXPECT_GT(disarm_time, 0.0);
  r.core->requestArm(r.now);
  r.armAndWalk();
  FirmwareCore::Output o{};
  while ((o = r.tick(false)).mode == FirmwareMode::kWalking) ASSERT_LT(r.seq, 100000);
  EXPECT_EQ(o.trip, Trip::kStale);
  EXPECT_EQ(r.core->lastTrip(), Trip::kStale);
  EXPECT_EQ(r.core->firstTrip(), Trip::kDisarm);
  EXPECT_EQ(r.core->firstTripSensorTime(), disarm_time);
  EXPECT_GT(r.core->lastTripSensorTime(), disarm_time);  // the newest state before the stream stopped
}

// A machine stall that froze the loop as well (one 30 ms gap between ticks) is not a dead stream:
// with the timed loop's cap of two periods per tick, only the loop's own running time counts.
TEST(FirmwareSafety, AStalledLoopIsNotAStaleStream) {
  Rig r;
  r.cfg.stale_tick_cap_ms = 2.0;
  r.core = std::make_unique<FirmwareCore>(gains::kGaits, gains::kGaitCount, r.cfg);
  r.armAndWalk();
  r.now += 30 * kMs;  // the whole machine stalled
  EXPECT_EQ(r.tick(false).mode, FirmwareMode::kWalking);
  EXPECT_EQ(r.tick().mode, FirmwareMode::kWalking);  // the stream was there all along
  // A stream that really stopped still trips after stale_ms of ticks.
  int ticks = 0;
  while (r.tick(false).mode == FirmwareMode::kWalking) ASSERT_LT(++ticks, 100);
  EXPECT_NEAR(ticks, 20, 1);
  EXPECT_EQ(r.core->lastTrip(), Trip::kStale);
}

// Each state trip: walking, one state beyond the limit, safe mode latched, counted by name.
void expectTrip(Trip expected, const std::function<void(SensedState&)>& spoil) {
  Rig r;
  r.armAndWalk();
  spoil(r.s.state);
  const FirmwareCore::Output o = r.tick();
  EXPECT_EQ(o.mode, FirmwareMode::kSafe) << tripName(expected);
  EXPECT_EQ(o.trip, expected) << tripName(o.trip);
  EXPECT_EQ(r.core->trips(expected), 1);
  EXPECT_TRUE(o.damping);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(r.tick().mode, FirmwareMode::kSafe);
  // Arming on a state that still trips is refused; it waits for a good state.
  r.core->requestArm(r.now);
  EXPECT_EQ(r.tick().mode, FirmwareMode::kSafe);
}

TEST(FirmwareSafety, FallTripsOnTorsoPitch) {
  expectTrip(Trip::kFall, [](SensedState& s) { s.torso_pitch = 0.8; });
}
TEST(FirmwareSafety, FallTripsOnHipHeight) {
  // Both knees folded (whichever leg the tracker then calls stance, the hip is 0.42 m up).
  expectTrip(Trip::kFall,
             [](SensedState& s) { s.joint_position[kLeftKneeJoint] = s.joint_position[kRightKneeJoint] = 1.8; });
}
TEST(FirmwareSafety, JointPositionBeyondRangeTrips) {
  expectTrip(Trip::kJointPosition, [](SensedState& s) { s.joint_position[kShoulderJoint] = 1.75; });
}
TEST(FirmwareSafety, JointRateBeyondLimitTrips) {
  expectTrip(Trip::kJointRate, [](SensedState& s) { s.joint_velocity[kElbowJoint] = 45.0; });
}

// The phase beyond its limit with the swing foot still in the air (forged: a real state that far
// along would usually be a touchdown).
TEST(TripMonitor, MissedTouchdownTripsOnPhase) {
  TripMonitor m(TripLimits{});
  Rig r;
  WalkingController::Tick t{};
  t.control.valid = true;
  t.q = Eigen::Map<const Vec7<double>>(gains::kGaits[0].fixed_point);
  m.restart(0.0);
  t.control.s = 1.49;
  EXPECT_EQ(m.checkTick(r.s.state, t, gains::kGaits[0]), Trip::kNone);
  t.control.s = 1.51;
  EXPECT_EQ(m.checkTick(r.s.state, t, gains::kGaits[0]), Trip::kMissedTouchdown);
}

TEST(FirmwareSafety, MissedTouchdownTripsOnStepTime) {
  Rig r;
  r.armAndWalk();
  // The robot frozen mid-step: no touchdown for twice the gait's step duration.
  const double limit_ms = 2.0 * gains::kGaits[0].step_duration_s * 1e3;
  FirmwareCore::Output o{};
  int ms = 0;
  while ((o = r.tick()).mode == FirmwareMode::kWalking) ASSERT_LT(++ms, 5000);
  EXPECT_EQ(o.trip, Trip::kMissedTouchdown);
  EXPECT_NEAR(ms, limit_ms - 50, 5);  // the walk had run 50 ms of ramp-in before
}

TEST(FirmwareSafety, LoopFaultsAndDisarmTrip) {
  for (Trip t : {Trip::kOverrun, Trip::kClockError, Trip::kReceiveError}) {
    Rig r;
    r.armAndWalk();
    r.core->reportFault(t);
    const FirmwareCore::Output o = r.tick();
    EXPECT_EQ(o.trip, t);
    EXPECT_EQ(r.core->trips(t), 1);
  }
  Rig r;
  r.armAndWalk();
  r.core->requestDisarm();
  EXPECT_EQ(r.tick().trip, Trip::kDisarm);
  r.core->requestArm(r.now);
  EXPECT_EQ(r.tick().mode, FirmwareMode::kRampIn);
  r.core->requestArm(r.now);  // already armed: ignored, counted
  EXPECT_EQ(r.core->armsIgnored(), 1);
}

TEST(TripMonitor, SaturationForSaturationMsTrips) {
  TripMonitor m(TripLimits{});
  Rig r;
  WalkingController::Tick t{};
  t.control.valid = true;
  t.control.saturated = true;
  t.q = Eigen::Map<const Vec7<double>>(gains::kGaits[0].fixed_point);
  t.control.s = 0.5;
  m.restart(0.0);
  Trip got = Trip::kNone;
  int ms = 0;
  for (; ms < 1000 && got == Trip::kNone; ++ms) {
    r.s.state.time_s = ms * 1e-3;
    got = m.checkTick(r.s.state, t, gains::kGaits[0]);
  }
  EXPECT_EQ(got, Trip::kTorqueSaturation);
  EXPECT_EQ(ms, 101);  // saturated at 0..100 ms: 100 ms in a row
  t.control.saturated = false;
  EXPECT_EQ(m.checkTick(r.s.state, t, gains::kGaits[0]), Trip::kNone);  // and the run resets
}

TEST(TripMonitor, SingularDecouplingOrNonFiniteTorqueTrips) {
  TripMonitor m(TripLimits{});
  Rig r;
  WalkingController::Tick t{};
  t.q = Eigen::Map<const Vec7<double>>(gains::kGaits[0].fixed_point);
  t.control.valid = false;  // what hzdControl reports for a singular decoupling matrix (u = 0)
  EXPECT_EQ(m.checkTick(r.s.state, t, gains::kGaits[0]), Trip::kInvalidControl);
  t.control.valid = true;
  t.command.torque[3] = std::nan("");
  EXPECT_EQ(m.checkTick(r.s.state, t, gains::kGaits[0]), Trip::kInvalidControl);
}

TEST(FirmwareSafety, ArmAtStartWalksOnTheFirstStateWithoutRamp) {
  FirmwareConfig cfg;
  cfg.arm_at_start = true;
  cfg.ramp_ms = 0;
  Rig r;
  r.core = std::make_unique<FirmwareCore>(gains::kGaits, gains::kGaitCount, cfg);
  EXPECT_EQ(r.tick().mode, FirmwareMode::kWalking);
  // A standing start-up request does not expire while the plant is not there yet.
  Rig late;
  late.core = std::make_unique<FirmwareCore>(gains::kGaits, gains::kGaitCount, cfg);
  for (int i = 0; i < 2000; ++i) late.tick(false);
  EXPECT_EQ(late.tick().mode, FirmwareMode::kWalking);
}

TEST(FirmwareSafety, FreshTickCounterSaturatesInsteadOfOverflowing) {
  Rig r;
  r.core->forgeFreshTicksForTest(std::numeric_limits<std::int64_t>::max() - 2);
  for (int i = 0; i < 5; ++i) r.tick();
  EXPECT_EQ(r.core->freshTicks(), std::numeric_limits<std::int64_t>::max() - 1);
  for (int i = 0; i < 25; ++i) r.tick(false);
  EXPECT_EQ(r.core->freshTicks(), 0);
}

}  // namespace
}  // namespace biped

namespace biped {
namespace {

// Issue 20's review: a robot lowered from a stand (both switches open, the stance foot not yet
// loaded) armed on the IMU's raw pitch; with an IMU offset of +0.017 rad or more step 1 came out
// long, a touchdown was missed and the robot fell. Now the request waits for an absolute pitch
// reference (a foot down at a step's start here) and is counted once.
TEST(FirmwareSafety, ArmingWaitsForAnAbsolutePitchReference) {
  Rig r;
  r.s.state.has_joint_velocity = false;  // a robot's raw stream: the pitch is estimated
  r.s.state.foot_contact[kLeftLeg] = r.s.state.foot_contact[kRightLeg] = false;
  r.s.state.torso_pitch += 0.02;  // the IMU's mounting offset
  for (int i = 0; i < 5; ++i) r.tick();
  r.core->requestArm(r.now);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(r.tick().mode, FirmwareMode::kWaiting) << i;
  EXPECT_EQ(r.core->armsWithoutPitchReference(), 1);
  EXPECT_EQ(r.core->armings(), 0);
  r.s.state.foot_contact[kLeftLeg] = true;  // set down: the toe line at the step's start
  EXPECT_EQ(r.tick().mode, FirmwareMode::kRampIn);
  EXPECT_EQ(r.core->armings(), 1);
  EXPECT_NEAR(r.core->walking().estimator().pitchFilter().pitch(), gains::kGaits[0].fixed_point[kTorsoPitch], 1e-3);
}

}  // namespace
}  // namespace biped
