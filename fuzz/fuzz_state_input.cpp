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
// Signed messages (issue 25): a second receiver holds a fixed key. It takes the raw bytes of 1 as
// a state (the signature check on anything), the state of 2 signed with its key (which must pass
// the check: never dropped as unauthenticated), and the same bytes twice more as commands:
//  3. as a raw message for LcmStateReceiver::handleArm();
//  4. as the fields of an arm_command_t (action, seq, utime, key id, sender, timestamp offset)
//     signed with that key, then with one bit flipped where the bytes say (or none): a flipped
//     message must never be accepted, and every message must be counted exactly once;
//  5. and 6. the same for the speed command (walk_command_t, LcmStateReceiver::handleWalk): raw,
//     then its speed from the bytes, signed and maybe flipped; an accepted speed lies in the
//     speed library's range and goes to the core, which walks that library.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "biped_lcm/arm_command_t.hpp"
#include "biped_lcm/robot_state_t.hpp"
#include "biped_lcm/walk_command_t.hpp"
#include "commander/firmware_core.h"
#include "commander/input_validator.h"
#include "gait_library.h"
#include "platform/state_mailbox.h"
#include "speed/speed_library.h"
#include "transport/lcm_io.h"
#include "transport/message_auth.h"

namespace {

using biped::ReceivedState;

// Armed from the start and re-armed after every trip, so fuzzed states reach the control law.
biped::FirmwareConfig fuzzConfig() {
  biped::FirmwareConfig c;
  c.arm_at_start = true;
  c.speed_library = &biped::gains::kSpeedLibrary;
  c.initial_speed_mps = 0.6;
  return c;
}

struct Pieces {
  biped::StateMailbox<ReceivedState> mailbox;
  biped::InputValidator validator;
  biped::LcmStateReceiver receiver{mailbox, validator};
  // With a key: signed states and commands (its own mailbox and validator, not ticked).
  biped::StateMailbox<ReceivedState> keyed_mailbox;
  biped::InputValidator keyed_validator;
  biped::LcmStateReceiver keyed{keyed_mailbox, keyed_validator};
  biped::FirmwareCore core{biped::gains::kGaits, biped::gains::kGaitCount, fuzzConfig()};
  std::uint64_t version = 0;
  std::int64_t now_ns = 1'000'000'000;
  std::int64_t seq = 0;
};

constexpr const char* kArmChannel = "ARM";
constexpr const char* kWalkChannel = "WALK_COMMAND";
constexpr const char* kStateChannel = "STATE";
constexpr std::int64_t kNowUs = 1'800'000'000'000'000;  // the receiver's CLOCK_REALTIME, fixed

biped::OperatorKey fuzzKey() {
  biped::OperatorKey k;
  k.id = 1;
  for (int i = 0; i < biped::kOperatorKeyBytes; ++i) k.bytes[i] = static_cast<std::uint8_t>(i * 7 + 1);
  return k;
}

const biped::PreparedKey& preparedFuzzKey() {
  static const biped::PreparedKey k = biped::prepareKey(fuzzKey());
  return k;
}

Pieces& pieces() {
  static Pieces* p = [] {
    if (!biped::initCrypto()) std::abort();
    auto* q = new Pieces();  // never destroyed: no exit-time ordering issues
    biped::OperatorKeyRing ring;
    ring.keys[0] = fuzzKey();
    ring.count = 1;
    q->keyed.configureAuth(ring, biped::AuthWindow{}, kArmChannel, kStateChannel);
    q->keyed.configureSpeedCommands(kWalkChannel, q->core.minSpeed(), q->core.maxSpeed());
    return q;
  }();
  return *p;
}

std::int64_t commandsCounted(const biped::LcmStateReceiver& r) {
  std::int64_t n = 0;
  for (int a = 0; a < biped::kNumAuthOutcomes; ++a) n += r.commands().count(static_cast<biped::AuthOutcome>(a));
  return n;
}

// One operator command through the receiver: counted exactly once; acted on only if accepted.
void handleCommand(Pieces& p, const std::uint8_t* data, std::uint32_t size, bool must_reject) {
  const std::int64_t counted = commandsCounted(p.keyed);
  const std::int64_t accepted = p.keyed.commands().count(biped::AuthOutcome::kAccepted);
  const std::int64_t acted = p.keyed.armRequests() + p.keyed.disarmRequests();
  p.keyed.handleArm(data, size, kNowUs);
  if (commandsCounted(p.keyed) != counted + 1) std::abort();
  const bool was_accepted = p.keyed.commands().count(biped::AuthOutcome::kAccepted) != accepted;
  if (must_reject && was_accepted) std::abort();  // a changed bit got through
  if (p.keyed.armRequests() + p.keyed.disarmRequests() != acted + (was_accepted ? 1 : 0)) std::abort();
}

// One speed command: counted exactly once; taken only if accepted, and then inside the range.
void handleSpeed(Pieces& p, const std::uint8_t* data, std::uint32_t size, bool must_reject) {
  const std::int64_t counted = commandsCounted(p.keyed);
  const std::int64_t taken = p.keyed.speedCommands();
  p.keyed.handleWalk(data, size, kNowUs);
  if (commandsCounted(p.keyed) != counted + 1) std::abort();
  if (p.keyed.speedCommands() == taken) return;
  if (must_reject || p.keyed.speedCommands() != taken + 1) std::abort();
  const double v = p.keyed.commandedSpeed();
  if (!(v >= p.core.minSpeed() && v <= p.core.maxSpeed())) std::abort();
  p.core.commandSpeed(v);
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
  p.keyed_validator.resetOrdering();
  p.keyed.handle(data, raw_size, p.now_ns);

  // 3. Raw bytes as an operator command.
  handleCommand(p, data, raw_size, false);
  // 4. The bytes as a signed command's fields, maybe with one bit flipped.
  if (size >= 32) {
    biped_lcm::arm_command_t m{};
    m.action = static_cast<std::int8_t>(data[0] % 4);
    m.seq = readInt64(data + 1);
    m.utime = readInt64(data + 9);
    const std::int32_t sender = static_cast<std::int32_t>(data[17] % 20);
    // Within about +-2.1 s of the receiver's clock: both sides of the 1 s window.
    const std::int64_t offset = static_cast<std::int64_t>(static_cast<std::int32_t>(readInt64(data + 18))) / 1000;
    const biped::OperatorKey key = fuzzKey();
    std::uint8_t buf[256];
    const int n = biped::signMessage(m, key, sender, kNowUs + offset, kArmChannel, buf, static_cast<int>(sizeof buf));
    if (n <= 0) std::abort();
    const unsigned flip = static_cast<unsigned>(data[26]) | (static_cast<unsigned>(data[27]) << 8u);
    const bool flipped = flip < static_cast<unsigned>(n) * 8u;
    if (flipped) buf[flip / 8] ^= static_cast<std::uint8_t>(1u << (flip % 8));
    handleCommand(p, buf, static_cast<std::uint32_t>(n), flipped);
  }
  // 5. Raw bytes as a speed command; 6. the bytes as its fields, signed, maybe flipped.
  handleSpeed(p, data, raw_size, false);
  if (size >= 32) {
    biped_lcm::walk_command_t w{};
    w.seq = readInt64(data + 1);
    w.speed_mps = readDouble(data + 9);
    const std::int32_t sender = static_cast<std::int32_t>(data[17] % 20);
    const std::int64_t offset = static_cast<std::int64_t>(static_cast<std::int32_t>(readInt64(data + 18))) / 1000;
    std::uint8_t buf[256];
    const int n =
        biped::signMessage(w, fuzzKey(), sender, kNowUs + offset, kWalkChannel, buf, static_cast<int>(sizeof buf));
    if (n <= 0) std::abort();
    const unsigned flip = static_cast<unsigned>(data[28]) | (static_cast<unsigned>(data[29]) << 8u);
    const bool flipped = flip < static_cast<unsigned>(n) * 8u;
    if (flipped) buf[flip / 8] ^= static_cast<std::uint8_t>(1u << (flip % 8));
    handleSpeed(p, buf, static_cast<std::uint32_t>(n), flipped);
  }

  // 2. The same bytes as field values, encoded properly.
  static const biped_lcm::robot_state_t kPlausible = plausibleState();
  static const int kEncodedSize = kPlausible.getEncodedSize();
  if (size < static_cast<std::size_t>(kEncodedSize)) return 0;
  biped_lcm::robot_state_t s = kPlausible;
  // Layout: [0,3) mask over 16 doubles (bit set: take the double from the bytes), bit 16: take
  // seq/utime from the bytes, bit 17: no joint velocities (the firmware differentiates);
  // [3,131) the 16 doubles; [131,133) foot contacts; [133,149) seq, utime.
  const unsigned mask =
      static_cast<unsigned>(data[0]) | (static_cast<unsigned>(data[1]) << 8u) | (static_cast<unsigned>(data[2]) << 16u);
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
  // The same state signed: it must pass the signature check.
  const biped::PreparedKey& key = preparedFuzzKey();
  const std::int64_t passed = p.keyed.stateAuth().count(biped::AuthOutcome::kAccepted);
  const int m = biped::signMessage(s, key, 1000, biped::realtimeUs(), kStateChannel, buf, static_cast<int>(sizeof buf));
  if (m != kEncodedSize) std::abort();
  p.keyed.handle(buf, static_cast<std::uint32_t>(m), p.now_ns);
  if (p.keyed.stateAuth().count(biped::AuthOutcome::kAccepted) != passed + 1) std::abort();
  return 0;
}
