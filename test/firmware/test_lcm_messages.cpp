// Every message type survives encode/decode with its values (catches the LCM 1.3.1 aliasing
// miscompile that turned double arrays into zeros), and decoding rejects the wrong type.
#include <gtest/gtest.h>

#include "biped_lcm/loop_timing_t.hpp"
#include "biped_lcm/motor_command_t.hpp"
#include "biped_lcm/plant_truth_t.hpp"
#include "biped_lcm/robot_state_t.hpp"
#include "biped_lcm/supervisor_status_t.hpp"

namespace {

template <typename M>
M roundTrip(const M& m) {
  std::vector<std::uint8_t> buf(m.getEncodedSize());
  EXPECT_EQ(m.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  M out{};
  EXPECT_EQ(out.decode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return out;
}

TEST(LcmMessages, StateAndCommandRoundTrip) {
  biped_lcm::robot_state_t s{};
  s.seq = 42;
  s.utime = 123456789;
  for (int j = 0; j < 6; ++j) {
    s.joint_position[j] = 0.1 * (j + 1) - 0.35;
    s.joint_velocity[j] = -1.5 + j;
  }
  s.has_joint_velocity = true;
  s.imu_pitch = 0.0625;
  s.gyro_pitch_rate = -0.75;
  s.accel[0] = -0.125;
  s.accel[1] = 9.8125;
  s.foot_contact[1] = true;
  const biped_lcm::robot_state_t d = roundTrip(s);
  EXPECT_EQ(d.seq, 42);
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(d.joint_position[j], s.joint_position[j]);
    EXPECT_EQ(d.joint_velocity[j], s.joint_velocity[j]);
  }
  EXPECT_TRUE(d.has_joint_velocity);
  EXPECT_EQ(d.imu_pitch, 0.0625);
  EXPECT_EQ(d.gyro_pitch_rate, -0.75);
  EXPECT_EQ(d.accel[0], -0.125);
  EXPECT_EQ(d.accel[1], 9.8125);
  EXPECT_TRUE(d.foot_contact[1]);
  EXPECT_FALSE(d.foot_contact[0]);

  biped_lcm::motor_command_t c{};
  c.state_seq = 41;
  for (int j = 0; j < 6; ++j) c.torque[j] = 10.0 * j - 25.0;
  c.controller_index = 5;
  const biped_lcm::motor_command_t dc = roundTrip(c);
  for (int j = 0; j < 6; ++j) EXPECT_EQ(dc.torque[j], c.torque[j]);
  EXPECT_EQ(dc.controller_index, 5);
}

TEST(LcmMessages, StatusTruthTimingRoundTrip) {
  biped_lcm::supervisor_status_t st{};
  for (int i = 0; i < 9; ++i) st.best_candidates_kg[i] = 0.05 * i;
  st.p_hat_kg = 0.25;
  EXPECT_EQ(roundTrip(st).best_candidates_kg[8], 0.4);
  EXPECT_EQ(roundTrip(st).p_hat_kg, 0.25);
  biped_lcm::plant_truth_t t{};
  t.hip_position[0] = 3.5;
  t.contact_force[3] = 300.0;
  EXPECT_EQ(roundTrip(t).hip_position[0], 3.5);
  for (int j = 0; j < 6; ++j) {
    t.joint_position[j] = 0.25 * j - 0.5;
    t.joint_velocity[j] = 1.5 - j;
  }
  t.torso_pitch = 0.03125;
  t.torso_pitch_rate = -0.375;
  t.gyro_bias = 0.004;
  t.accel_bias[0] = -0.03;
  t.accel_bias[1] = 0.045;
  t.imu_mounting_offset = -0.0175;
  t.foot_contact[1] = true;
  const biped_lcm::plant_truth_t dt = roundTrip(t);
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(dt.joint_position[j], t.joint_position[j]);
    EXPECT_EQ(dt.joint_velocity[j], t.joint_velocity[j]);
  }
  EXPECT_EQ(dt.torso_pitch, 0.03125);
  EXPECT_EQ(dt.torso_pitch_rate, -0.375);
  EXPECT_EQ(dt.gyro_bias, 0.004);
  EXPECT_EQ(dt.accel_bias[0], -0.03);
  EXPECT_EQ(dt.accel_bias[1], 0.045);
  EXPECT_EQ(dt.imu_mounting_offset, -0.0175);
  EXPECT_TRUE(dt.foot_contact[1]);
  EXPECT_EQ(roundTrip(t).contact_force[3], 300.0);
  biped_lcm::loop_timing_t lt{};
  lt.exec_time_us[2] = 12.5;
  lt.drops[3] = 7;
  lt.latency_histogram[31] = 9;
  EXPECT_EQ(roundTrip(lt).exec_time_us[2], 12.5);
  EXPECT_EQ(roundTrip(lt).drops[3], 7);
  EXPECT_EQ(roundTrip(lt).latency_histogram[31], 9);
}

TEST(LcmMessages, WrongTypeDoesNotDecode) {
  biped_lcm::motor_command_t c{};
  std::vector<std::uint8_t> buf(c.getEncodedSize());
  c.encode(buf.data(), 0, static_cast<int>(buf.size()));
  biped_lcm::robot_state_t s{};
  EXPECT_LT(s.decode(buf.data(), 0, static_cast<int>(buf.size())), 0);  // fingerprint mismatch
}

}  // namespace
