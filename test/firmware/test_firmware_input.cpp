// The firmware's input path without a network: every kind of bad state is dropped and counted
// by reason; safe mode is entered after stale_ms without valid states and left as documented.
#include <gtest/gtest.h>

#include <random>

#include "commander/firmware_core.h"
#include "transport/lcm_io.h"
#include "biped_lcm/motor_command_t.hpp"
#include "biped_lcm/robot_state_t.hpp"
#include "gait_library.h"

namespace biped {
namespace {

biped_lcm::robot_state_t validState(std::int64_t seq) {
  biped_lcm::robot_state_t s{};
  s.seq = seq;
  s.utime = 1000 * seq;
  const GaitParameters& g = gains::kGaits[0];
  // Left stance: model stance hip/knee are the left joints.
  s.joint_position[0] = g.fixed_point[kStanceHip];
  s.joint_position[1] = g.fixed_point[kStanceKnee];
  s.joint_position[2] = g.fixed_point[kSwingHip];
  s.joint_position[3] = g.fixed_point[kSwingKnee];
  s.joint_position[4] = g.fixed_point[kShoulder];
  s.joint_position[5] = g.fixed_point[kElbow];
  s.has_joint_velocity = true;  // exact velocities (the ideal profile); zeros here
  s.imu_pitch = g.fixed_point[kTorsoPitch];
  s.foot_contact[0] = true;
  return s;
}

std::vector<std::uint8_t> encode(const biped_lcm::robot_state_t& s) {
  std::vector<std::uint8_t> b(s.getEncodedSize());
  s.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

struct InputPath {
  StateMailbox<ReceivedState> mailbox;
  InputValidator validator;
  LcmStateReceiver receiver{mailbox, validator};
  void feed(const std::vector<std::uint8_t>& b) { receiver.handle(b.data(), static_cast<std::uint32_t>(b.size()), 0); }
};

TEST(FirmwareInput, EveryBadStateIsDroppedAndCountedByReason) {
  InputPath in;
  in.feed(encode(validState(10)));
  EXPECT_EQ(in.validator.accepted(), 1);

  std::mt19937 rng(3);
  std::vector<std::uint8_t> garbage(200);
  for (auto& b : garbage) b = static_cast<std::uint8_t>(rng());
  in.feed(garbage);
  EXPECT_EQ(in.validator.drops(DropReason::kDecode), 1);

  biped_lcm::motor_command_t wrong{};
  std::vector<std::uint8_t> wb(wrong.getEncodedSize());
  wrong.encode(wb.data(), 0, static_cast<int>(wb.size()));
  in.feed(wb);
  EXPECT_EQ(in.validator.drops(DropReason::kDecode), 2);  // wrong type: fingerprint mismatch

  std::vector<std::uint8_t> longer = encode(validState(11));
  longer.push_back(0);
  in.feed(longer);
  EXPECT_EQ(in.validator.drops(DropReason::kWrongSize), 1);
  std::vector<std::uint8_t> shorter = encode(validState(11));
  shorter.pop_back();
  in.feed(shorter);
  EXPECT_EQ(in.validator.drops(DropReason::kDecode), 3);

  biped_lcm::robot_state_t nan = validState(12);
  nan.joint_velocity[2] = std::nan("");
  in.feed(encode(nan));
  biped_lcm::robot_state_t inf = validState(13);
  inf.imu_pitch = INFINITY;
  in.feed(encode(inf));
  EXPECT_EQ(in.validator.drops(DropReason::kNotFinite), 2);

  biped_lcm::robot_state_t range = validState(14);
  range.joint_position[1] = -1.0;  // knee hyperextended by a radian: a broken encoder
  in.feed(encode(range));
  EXPECT_EQ(in.validator.drops(DropReason::kOutOfRange), 1);

  in.feed(encode(validState(10)));  // repeats the accepted sequence number
  EXPECT_EQ(in.validator.drops(DropReason::kRepeatedSeq), 1);
  in.feed(encode(validState(9)));
  EXPECT_EQ(in.validator.drops(DropReason::kOldSeq), 1);
  biped_lcm::robot_state_t stale = validState(20);
  stale.utime = 5000;  // newer sequence, older time
  in.feed(encode(stale));
  EXPECT_EQ(in.validator.drops(DropReason::kStaleTime), 1);

  in.feed(encode(validState(21)));
  EXPECT_EQ(in.validator.accepted(), 2);
  ReceivedState latest;
  ASSERT_NE(in.mailbox.readIfNewer(0, latest), 0u);
  EXPECT_EQ(latest.seq, 21);  // nothing invalid reached the mailbox
}

ReceivedState received(std::int64_t seq, std::int64_t utime, std::int64_t received_ns) {
  ReceivedState r;
  r.seq = seq;
  r.utime = utime;
  r.received_ns = received_ns;
  const biped_lcm::robot_state_t m = validState(1);
  for (int j = 0; j < 6; ++j) r.state.joint_position[j] = m.joint_position[j];
  r.state.torso_pitch = m.imu_pitch;
  r.state.time_s = static_cast<double>(utime) * 1e-6;
  return r;
}

// One foreign message mid-stream (seq 2^62, utime 1e14 us) is dropped and counted by its reason;
// the genuine stream goes on without a gap.
TEST(InputResync, ForeignStateMidStreamIsDroppedAndTheStreamGoesOn) {
  InputValidator v(20'000'000);
  std::int64_t seq = 1, now = 1'000'000'000;
  for (; seq <= 100; ++seq, now += 1'000'000) ASSERT_TRUE(v.accept(received(seq, seq * 1000, now)));
  EXPECT_FALSE(v.accept(received(std::int64_t{1} << 62, 100'000'000'000'000, now)));
  EXPECT_EQ(v.drops(DropReason::kSeqJump), 1);
  EXPECT_FALSE(v.accept(received(seq, 100'000'000'000'000, now)));  // plausible seq, utime 1e14 us
  EXPECT_EQ(v.drops(DropReason::kUtimeJump), 1);
  for (int i = 0; i < 100; ++i, ++seq, now += 1'000'000) EXPECT_TRUE(v.accept(received(seq, seq * 1000, now)));
  EXPECT_EQ(v.accepted(), 200);
  EXPECT_EQ(v.resyncs(), 0);
  // Lost messages are no jump: 500 missing states over 0.5 s are accepted.
  seq += 500;
  now += 500'000'000;
  EXPECT_TRUE(v.accept(received(seq, seq * 1000, now)));
}

// A restarted publisher (seq back to 1, its clock back to 0) is dropped while the old stream could
// still be alive, and accepted after stale_ms without a valid state, once it is consistent.
TEST(InputResync, RestartedPublisherIsAcceptedAfterStaleness) {
  InputValidator v(20'000'000);
  std::int64_t now = 1'000'000'000;
  for (std::int64_t seq = 1; seq <= 500; ++seq, now += 1'000'000) ASSERT_TRUE(v.accept(received(seq, seq * 1000, now)));
  std::int64_t seq = 1;
  for (; now <= 1'000'000'000 + 499'000'000 + 20'000'000; ++seq, now += 1'000'000) EXPECT_FALSE(v.accept(received(seq, seq * 1000, now)));
  EXPECT_GT(v.drops(DropReason::kOldSeq), 15);
  EXPECT_EQ(v.drops(DropReason::kResyncing), 0);
  // Stale now: the new stream proves itself over kResyncMessages messages, then is the stream.
  for (int i = 1; i < InputValidator::kResyncMessages; ++i, ++seq, now += 1'000'000)
    EXPECT_FALSE(v.accept(received(seq, seq * 1000, now)));
  EXPECT_EQ(v.drops(DropReason::kResyncing), InputValidator::kResyncMessages - 1);
  EXPECT_TRUE(v.accept(received(seq, seq * 1000, now)));
  EXPECT_EQ(v.resyncs(), 1);
  ++seq;
  now += 1'000'000;
  EXPECT_TRUE(v.accept(received(seq, seq * 1000, now)));
}

// After staleness a single foreign message is only a candidate: the genuine stream, coming back,
// is accepted at once, and a candidate needs consecutive consistent messages.
TEST(InputResync, OneForeignMessageNeverLocksOutTheStream) {
  InputValidator v(20'000'000);
  std::int64_t now = 1'000'000'000;
  std::int64_t seq = 1;
  for (; seq <= 50; ++seq, now += 1'000'000) ASSERT_TRUE(v.accept(received(seq, seq * 1000, now)));
  now += 100'000'000;  // 100 ms of silence
  EXPECT_FALSE(v.accept(received(std::int64_t{1} << 62, 100'000'000'000'000, now)));
  EXPECT_EQ(v.drops(DropReason::kResyncing), 1);
  seq += 100;
  EXPECT_TRUE(v.accept(received(seq, seq * 1000, now + 1'000'000)));
  EXPECT_EQ(v.resyncs(), 0);
  // Foreign messages that do not follow each other never make a stream.
  now += 100'000'000;
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(v.accept(received((std::int64_t{1} << 40) * (i % 2 ? 1 : 3), 5'000'000'000 * (i + 1), now + i)));
  EXPECT_EQ(v.resyncs(), 0);
}

}  // namespace
}  // namespace biped

namespace biped {
namespace {

// The raw-sensor fields: the accelerometer and gyro are validated against their full scales, and
// a state without joint velocities gets finite differences of the encoder angles over the
// measured time between accepted states.
TEST(FirmwareInput, ImuFieldsAreValidated) {
  InputPath in;
  biped_lcm::robot_state_t s = validState(1);
  s.accel[1] = std::nan("");
  in.feed(encode(s));
  s.seq = 2;
  s.accel[1] = 9.81;
  s.accel[0] = 200.0;  // beyond a 16 g accelerometer
  in.feed(encode(s));
  s.seq = 3;
  s.accel[0] = 0.0;
  s.gyro_pitch_rate = -40.0;  // beyond a 2000 deg/s gyro
  in.feed(encode(s));
  s.seq = 4;
  s.gyro_pitch_rate = INFINITY;
  in.feed(encode(s));
  EXPECT_EQ(in.validator.drops(DropReason::kNotFinite), 2);
  EXPECT_EQ(in.validator.drops(DropReason::kOutOfRange), 2);
  s.seq = 5;
  s.gyro_pitch_rate = -0.5;
  s.accel[0] = 1.5;
  in.feed(encode(s));
  ReceivedState latest;
  ASSERT_NE(in.mailbox.readIfNewer(0, latest), 0u);
  EXPECT_EQ(latest.state.torso_pitch_rate, -0.5);  // the firmware's pitch rate is the gyro
  EXPECT_EQ(latest.state.torso_pitch, s.imu_pitch);  // and its pitch the IMU's own
  EXPECT_EQ(latest.state.accel[0], 1.5);
}

TEST(FirmwareInput, WithoutJointVelocitiesTheFirmwareDifferentiatesAcceptedStates) {
  InputPath in;
  biped_lcm::robot_state_t s = validState(1);
  s.has_joint_velocity = false;
  s.joint_velocity[0] = std::nan("");  // not measured: ignored
  in.feed(encode(s));
  ReceivedState latest;
  std::uint64_t v = in.mailbox.readIfNewer(0, latest);
  ASSERT_NE(v, 0u);
  for (double x : latest.state.joint_velocity) EXPECT_EQ(x, 0.0);  // nothing to difference yet
  biped_lcm::robot_state_t bad = s;
  bad.seq = 2;
  bad.utime = s.utime + 1000;
  bad.joint_position[1] += 0.5;  // an encoder jump: 500 rad/s, dropped
  in.feed(encode(bad));
  EXPECT_EQ(in.validator.drops(DropReason::kOutOfRange), 1);
  biped_lcm::robot_state_t next = s;
  next.seq = 3;
  next.utime = s.utime + 2000;  // 2 ms after the last accepted state
  for (int j = 0; j < 6; ++j) next.joint_position[j] += 0.002 * (j + 1);
  in.feed(encode(next));
  v = in.mailbox.readIfNewer(v, latest);
  ASSERT_NE(v, 0u);
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(latest.state.joint_velocity[j], 1.0 * (j + 1), 1e-9);
  EXPECT_FALSE(latest.state.has_joint_velocity);
}

// Found by the fuzzer: timestamps at the ends of int64 overflowed the tick computation.
TEST(FirmwareInput, ImplausibleTimestampsAreDropped) {
  InputPath in;
  biped_lcm::robot_state_t s = validState(1);
  s.utime = -9'000'000'000'000'000'000;
  in.feed(encode(s));
  s.seq = 2;
  s.utime = 9'000'000'000'000'000'000;
  in.feed(encode(s));
  EXPECT_EQ(in.validator.drops(DropReason::kOutOfRange), 2);
  EXPECT_EQ(in.validator.accepted(), 0);
}

TEST(WalkingController, ImplausibleTimeGapsDoNotReachTheEstimators) {
  SupervisorConfig cfg;
  WalkingController c(gains::kGaits, gains::kGaitCount, cfg, 0);
  SensedState s;
  const GaitParameters& g = gains::kGaits[0];
  const int order[6] = {kStanceHip, kStanceKnee, kSwingHip, kSwingKnee, kShoulder, kElbow};
  for (int j = 0; j < 6; ++j) s.joint_position[j] = g.fixed_point[order[j]];
  s.torso_pitch = g.fixed_point[kTorsoPitch];
  for (double t : {-9e12, 9e12, 1e300, std::nan(""), 0.001}) {
    s.time_s = t;
    const WalkingController::Tick tick = c.tick(s);
    EXPECT_TRUE(std::isfinite(tick.command.torque[0]));
  }
  EXPECT_LT(c.supervisor().timeInStep(), 1.0);
}

}  // namespace
}  // namespace biped
