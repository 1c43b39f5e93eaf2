// libFuzzer target: arbitrary bytes through the firmware's input path.
//
// Each input is used twice:
//  1. as a raw LCM message for LcmStateReceiver::handle() (decode failures, wrong sizes, and,
//     for inputs mutated from the seed corpus, decodable states with arbitrary field values);
//  2. if it is at least as long as an encoded robot_state_t, as field values: a plausible state
//     (the first gait's fixed point) whose fields are overwritten with doubles memcpy'd from the
//     bytes, selected by a mask, then encoded properly and handled, so NaN, infinities, huge and
//     subnormal values reach the validator and, when accepted, the controller.
// After each handle() the mailbox is read and a fresh state runs one FirmwareCore tick.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "app/firmware_core.h"
#include "app/input_validator.h"
#include "app/lcm_io.h"
#include "app/state_mailbox.h"
#include "biped_lcm/robot_state_t.hpp"
#include "gait_library.h"

namespace {

using biped::ReceivedState;

// Armed from the start and re-armed after every trip, so fuzzed states reach the control law.
biped::FirmwareConfig fuzzConfig() {
  biped::FirmwareConfig c;
  c.arm_at_start = true;
  return c;
}

struct Pieces {
  biped::StateMailbox<ReceivedState> mailbox;
  biped::InputValidator validator;
  biped::LcmStateReceiver receiver{mailbox, validator};
  biped::FirmwareCore core{biped::gains::kGaits, biped::gains::kGaitCount, fuzzConfig()};
  std::uint64_t version = 0;
  std::int64_t now_ns = 1'000'000'000;
  std::int64_t seq = 0;
};

Pieces& pieces() {
  static Pieces* p = new Pieces();  // never destroyed: no exit-time ordering issues
  return *p;
}

// Reads the mailbox; a new state runs one tick. Also checks what must hold for any input.
void tickIfFresh(Pieces& p) {
  ReceivedState latest{};
  const std::uint64_t v = p.mailbox.readIfNewer(p.version, latest);
  p.now_ns += 1'000'000;  // 1 kHz
  if (p.core.mode() == biped::FirmwareMode::kSafe) p.core.requestArm(p.now_ns);
  const biped::FirmwareCore::Output out = p.core.tick(v != 0 ? &latest : nullptr, p.now_ns);
  if (v == 0) return;
  p.version = v;
  // The validator let it through: it must be finite (the contract of InputValidator).
  for (int j = 0; j < biped::kNumPhysicalJoints; ++j)
    if (!std::isfinite(latest.state.joint_position[j]) || !std::isfinite(latest.state.joint_velocity[j])) std::abort();
  if (!std::isfinite(latest.state.torso_pitch) || !std::isfinite(latest.state.torso_pitch_rate) ||
      !std::isfinite(latest.state.accel[0]) || !std::isfinite(latest.state.accel[1]))
    std::abort();
  // A finite, in-range state must never produce a non-finite torque.
  for (int j = 0; j < biped::kNumPhysicalJoints; ++j)
    if (!std::isfinite(out.command.torque[j])) std::abort();
}

biped_lcm::robot_state_t plausibleState() {
  using namespace biped;
  const GaitParameters& g = gains::kGaits[0];
  const int order[kNumPhysicalJoints] = {kStanceHip, kStanceKnee, kSwingHip, kSwingKnee, kShoulder, kElbow};
  biped_lcm::robot_state_t s{};
  for (int j = 0; j < kNumPhysicalJoints; ++j) {
    s.joint_position[j] = g.fixed_point[order[j]];
    s.joint_velocity[j] = g.fixed_point[kNumCoords + order[j]];
  }
  s.has_joint_velocity = true;
  s.imu_pitch = g.fixed_point[kTorsoPitch];
  s.gyro_pitch_rate = g.fixed_point[kNumCoords + kTorsoPitch];
  s.accel[1] = 9.81;
  s.foot_contact[0] = 1;
  return s;
}

double readDouble(const std::uint8_t* p) {
  double d;
  std::memcpy(&d, p, sizeof d);
  return d;
}
std::int64_t readInt64(const std::uint8_t* p) {
  std::int64_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Pieces& p = pieces();
  // Each input starts a fresh ordering history, so one huge seq cannot lock out all later inputs.
  p.validator.resetOrdering();

  // 1. Raw bytes as a message.
  const auto raw_size = static_cast<std::uint32_t>(size > 0xffffffffu ? 0xffffffffu : size);
  p.receiver.handle(data, raw_size, p.now_ns);
  tickIfFresh(p);

  // 2. The same bytes as field values, encoded properly.
  static const biped_lcm::robot_state_t kPlausible = plausibleState();
  static const int kEncodedSize = kPlausible.getEncodedSize();
  if (size < static_cast<std::size_t>(kEncodedSize)) return 0;
  biped_lcm::robot_state_t s = kPlausible;
  // Layout: [0,3) mask over 16 doubles (bit set: take the double from the bytes), bit 16: take
  // seq/utime from the bytes, bit 17: no joint velocities (the firmware differentiates);
  // [3,131) the 16 doubles; [131,133) foot contacts; [133,149) seq, utime.
  const unsigned mask = static_cast<unsigned>(data[0]) | (static_cast<unsigned>(data[1]) << 8u) |
                        (static_cast<unsigned>(data[2]) << 16u);
  double* fields[16];
  for (int j = 0; j < 6; ++j) {
    fields[j] = &s.joint_position[j];
    fields[6 + j] = &s.joint_velocity[j];
  }
  fields[12] = &s.imu_pitch;
  fields[13] = &s.gyro_pitch_rate;
  fields[14] = &s.accel[0];
  fields[15] = &s.accel[1];
  for (int i = 0; i < 16; ++i)
    if (mask & (1u << i)) *fields[i] = readDouble(data + 3 + 8 * i);
  s.foot_contact[0] = static_cast<std::int8_t>(data[131]);
  s.foot_contact[1] = static_cast<std::int8_t>(data[132]);
  s.has_joint_velocity = (mask & (1u << 17)) == 0;
  if (mask & (1u << 16)) {
    s.seq = readInt64(data + 133);
    s.utime = readInt64(data + 141);
  } else {
    ++p.seq;
    s.seq = p.seq;
    s.utime = p.seq * 1000;
  }
  std::uint8_t buf[512];
  const int n = s.encode(buf, 0, static_cast<int>(sizeof buf));
  if (n != kEncodedSize) std::abort();  // a fixed-size message always encodes to its size
  p.receiver.handle(buf, static_cast<std::uint32_t>(n), p.now_ns);
  tickIfFresh(p);
  return 0;
}
