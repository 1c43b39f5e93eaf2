// Writes the seed corpus of fuzz_state_input into a directory (test/fuzz_corpus in the repo):
// valid encoded robot_state_t messages (each gait's fixed point, both contacts), a truncated and
// an over-long one, one with a wrong hash, and garbage. Usage: fuzz_make_corpus DIR
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "biped_lcm/robot_state_t.hpp"
#include "sensing/sensed_state.h"
#include "gait_library.h"

namespace {

void write(const std::string& dir, const std::string& name, const std::vector<std::uint8_t>& bytes) {
  const std::string path = dir + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    std::perror(path.c_str());
    return;
  }
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
}

std::vector<std::uint8_t> encode(const biped_lcm::robot_state_t& s) {
  std::vector<std::uint8_t> b(static_cast<std::size_t>(s.getEncodedSize()));
  s.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

biped_lcm::robot_state_t fixedPointState(int gait, std::int64_t seq, int stance) {
  using namespace biped;
  const GaitParameters& g = gains::kGaits[gait];
  const int order[kNumPhysicalJoints] = {kStanceHip, kStanceKnee, kSwingHip, kSwingKnee, kShoulder, kElbow};
  biped_lcm::robot_state_t s{};
  s.seq = seq;
  s.utime = seq * 1000;
  for (int j = 0; j < kNumPhysicalJoints; ++j) {
    s.joint_position[j] = g.fixed_point[order[j]];
    s.joint_velocity[j] = g.fixed_point[kNumCoords + order[j]];
  }
  s.has_joint_velocity = gait != 4;  // one seed without velocities (the realistic profile's encoders)
  s.imu_pitch = g.fixed_point[kTorsoPitch];
  s.gyro_pitch_rate = g.fixed_point[kNumCoords + kTorsoPitch];
  s.accel[0] = 0.0;
  s.accel[1] = 9.81;
  s.foot_contact[stance] = 1;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  write(dir, "valid_gait0_left", encode(fixedPointState(0, 1, 0)));
  write(dir, "valid_gait4_right", encode(fixedPointState(4, 7, 1)));
  write(dir, "valid_gait8_left", encode(fixedPointState(biped::gains::kGaitCount - 1, 1000000, 0)));
  std::vector<std::uint8_t> v = encode(fixedPointState(2, 2, 0));
  write(dir, "truncated", std::vector<std::uint8_t>(v.begin(), v.begin() + 60));
  std::vector<std::uint8_t> longer = v;
  longer.push_back(0);
  write(dir, "too_long", longer);
  std::vector<std::uint8_t> bad_hash = v;
  bad_hash[3] ^= 0x5a;
  write(dir, "wrong_hash", bad_hash);
  write(dir, "empty", {});
  std::vector<std::uint8_t> garbage(150);
  std::uint32_t x = 12345u;
  for (auto& b : garbage) {
    x = x * 1103515245u + 12345u;
    b = static_cast<std::uint8_t>(x >> 24);
  }
  write(dir, "garbage_150", garbage);
  // Field layout of the second interpretation (fuzz_state_input.cpp): mask 0x00ffff (all 16 doubles
  // from the bytes), NaN in the first joint, zeros elsewhere.
  std::vector<std::uint8_t> fields(160, 0);
  fields[0] = 0xff;
  fields[1] = 0xff;
  const std::uint8_t nan[8] = {0, 0, 0, 0, 0, 0, 0xf8, 0x7f};
  for (int i = 0; i < 8; ++i) fields[3 + static_cast<std::size_t>(i)] = nan[i];
  write(dir, "fields_nan", fields);
  return 0;
}
