// Signed operator commands (issue 25) without a network: the firmware's receiver acts only on
// ARM/DISARM signed with a key it holds, newer than the sender's last and within its clock window;
// a replay, any bit changed, an unknown key id or a foreign key is rejected and counted by reason;
// two keys are accepted during a rotation; key files that others may read are refused; checking
// allocates nothing.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "biped_lcm/arm_command_t.hpp"
#include "biped_lcm/robot_state_t.hpp"
#include "biped_lcm/walk_command_t.hpp"
#include "gait_library.h"
#include "support/allocation_counter.h"
#include "transport/lcm_io.h"
#include "transport/message_auth.h"
#include "transport/operator_key.h"

namespace biped {
namespace {

constexpr const char* kChannel = "ARM";
constexpr std::int64_t kNow = 1'800'000'000'000'000;  // CLOCK_REALTIME in us, a fixed "now"

using Bytes = std::vector<std::uint8_t>;

OperatorKeyRing ringOf(std::initializer_list<OperatorKey> keys) {
  OperatorKeyRing r;
  for (const OperatorKey& k : keys) r.keys[r.count++] = k;
  return r;
}

Bytes signedArm(const OperatorKey& key, std::int64_t ts, std::int8_t action = biped_lcm::arm_command_t::ACTION_ARM,
                std::int32_t sender = 1, const char* channel = kChannel) {
  biped_lcm::arm_command_t m{};
  m.seq = 1;
  m.action = action;
  Bytes b(256);
  b.resize(static_cast<std::size_t>(signMessage(m, key, sender, ts, channel, b.data(), static_cast<int>(b.size()))));
  return b;
}

constexpr const char* kWalkChannel = "WALK_COMMAND";

Bytes signedWalk(const OperatorKey& key, std::int64_t ts, double speed, std::int32_t sender = 1) {
  biped_lcm::walk_command_t m{};
  m.seq = 1;
  m.speed_mps = speed;
  Bytes b(256);
  b.resize(
      static_cast<std::size_t>(signMessage(m, key, sender, ts, kWalkChannel, b.data(), static_cast<int>(b.size()))));
  return b;
}

struct Receiver {
  StateMailbox<ReceivedState> mailbox;
  InputValidator validator;
  LcmStateReceiver rx{mailbox, validator};
  explicit Receiver(const OperatorKeyRing& keys, AuthWindow w = {}) { rx.configureAuth(keys, w, kChannel, "STATE"); }
  AuthOutcome feed(const Bytes& b, std::int64_t now = kNow) { return feedOn(false, b, now); }
  AuthOutcome feedWalk(const Bytes& b, std::int64_t now = kNow) { return feedOn(true, b, now); }
  AuthOutcome feedOn(bool walk, const Bytes& b, std::int64_t now) {
    const MessageVerifier& v = rx.commands();
    std::int64_t before[kNumAuthOutcomes];
    for (int a = 0; a < kNumAuthOutcomes; ++a) before[a] = v.count(static_cast<AuthOutcome>(a));
    if (walk)
      rx.handleWalk(b.data(), static_cast<std::uint32_t>(b.size()), now);
    else
      rx.handleArm(b.data(), static_cast<std::uint32_t>(b.size()), now);
    for (int a = 0; a < kNumAuthOutcomes; ++a)
      if (v.count(static_cast<AuthOutcome>(a)) != before[a]) return static_cast<AuthOutcome>(a);
    ADD_FAILURE() << "no outcome counted";
    return AuthOutcome::kAccepted;
  }
};

class CommandAuthTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(initCrypto()); }
  OperatorKey key1_ = generateOperatorKey(1);
};

TEST_F(CommandAuthTest, SpeedCommandsAreTakenOnlySignedAndInsideTheLibrarysRange) {
  Receiver r(ringOf({key1_}));
  r.rx.configureSpeedCommands(kWalkChannel, 0.3, 0.9);
  EXPECT_EQ(r.feedWalk(signedWalk(key1_, kNow, 0.8)), AuthOutcome::kAccepted);
  EXPECT_EQ(r.rx.speedCommands(), 1);
  EXPECT_EQ(r.rx.commandedSpeed(), 0.8);
  // Authentic but not a speed this firmware walks: counted as bad action, the speed unchanged.
  EXPECT_EQ(r.feedWalk(signedWalk(key1_, kNow + 1, 1.5)), AuthOutcome::kBadAction);
  EXPECT_EQ(r.feedWalk(signedWalk(key1_, kNow + 2, 0.1)), AuthOutcome::kBadAction);
  EXPECT_EQ(r.feedWalk(signedWalk(key1_, kNow + 3, std::nan(""))), AuthOutcome::kBadAction);
  EXPECT_EQ(r.rx.speedCommands(), 1);
  EXPECT_EQ(r.rx.commandedSpeed(), 0.8);
  // A replay, a flipped speed bit, a foreign key, a command signed for ARM's channel: rejected.
  const Bytes genuine = signedWalk(key1_, kNow + 4, 0.5);
  EXPECT_EQ(r.feedWalk(genuine), AuthOutcome::kAccepted);
  EXPECT_EQ(r.feedWalk(genuine), AuthOutcome::kReplay);
  Bytes flipped = signedWalk(key1_, kNow + 5, 0.5);
  flipped[25] ^= 0x01;  // the speed's exponent (after the fingerprint, seq and utime)
  EXPECT_EQ(r.feedWalk(flipped), AuthOutcome::kBadSignature);
  EXPECT_EQ(r.feedWalk(signedWalk(generateOperatorKey(1), kNow + 6, 0.7)), AuthOutcome::kBadSignature);
  Bytes for_arm(256);
  biped_lcm::walk_command_t m{};
  m.speed_mps = 0.7;
  for_arm.resize(static_cast<std::size_t>(
      signMessage(m, key1_, 1, kNow + 7, kChannel, for_arm.data(), static_cast<int>(for_arm.size()))));
  EXPECT_EQ(r.feedWalk(for_arm), AuthOutcome::kBadSignature);  // the MAC covers the channel's name
  EXPECT_EQ(r.rx.speedCommands(), 2);
  EXPECT_EQ(r.rx.commandedSpeed(), 0.5);
  EXPECT_EQ(r.rx.armRequests() + r.rx.disarmRequests(), 0);
}

TEST_F(CommandAuthTest, AFirmwareWalkingOneSpeedRefusesEverySpeedCommand) {
  Receiver r(ringOf({key1_}));
  r.rx.configureSpeedCommands(kWalkChannel, 0.0, 0.0);  // no speed library
  EXPECT_EQ(r.feedWalk(signedWalk(key1_, kNow, 0.6)), AuthOutcome::kBadAction);
  EXPECT_EQ(r.feedWalk(signedWalk(key1_, kNow + 1, 0.0)), AuthOutcome::kBadAction);
  EXPECT_EQ(r.rx.speedCommands(), 0);
}

TEST_F(CommandAuthTest, SignedArmAndDisarmAreActedOn) {
  Receiver r(ringOf({key1_}));
  EXPECT_EQ(r.feed(signedArm(key1_, kNow)), AuthOutcome::kAccepted);
  EXPECT_EQ(r.rx.armRequests(), 1);
  EXPECT_EQ(r.feed(signedArm(key1_, kNow + 1, biped_lcm::arm_command_t::ACTION_DISARM)), AuthOutcome::kAccepted);
  EXPECT_EQ(r.rx.disarmRequests(), 1);
  // Authentic but not a command: counted as such, never acted on.
  EXPECT_EQ(r.feed(signedArm(key1_, kNow + 2, 7)), AuthOutcome::kBadAction);
  EXPECT_EQ(r.rx.armRequests() + r.rx.disarmRequests(), 2);
  EXPECT_EQ(r.rx.commands().count(AuthOutcome::kAccepted), 2);
}

TEST_F(CommandAuthTest, ARecordedArmReplayedLaterIsRejectedAsAReplay) {
  Receiver r(ringOf({key1_}));
  const Bytes recorded = signedArm(key1_, kNow);
  ASSERT_EQ(r.feed(recorded), AuthOutcome::kAccepted);
  EXPECT_EQ(r.feed(recorded, kNow + 200000), AuthOutcome::kReplay);                    // 0.2 s later, byte for byte
  EXPECT_EQ(r.feed(signedArm(key1_, kNow - 1), kNow + 200000), AuthOutcome::kReplay);  // older than the last
  EXPECT_EQ(r.rx.armRequests(), 1);
  // Much later it is outside the window; and a firmware started after it was signed refuses it.
  EXPECT_EQ(r.feed(recorded, kNow + 5'000'000), AuthOutcome::kTooOld);
  Receiver restarted(ringOf({key1_}), AuthWindow{1000000, 1000000, kNow + 100});
  EXPECT_EQ(restarted.feed(recorded, kNow + 200), AuthOutcome::kTooOld);
  EXPECT_EQ(restarted.rx.armRequests(), 0);
}

TEST_F(CommandAuthTest, EveryOneBitChangeIsRejectedAndAChangedBodyIsABadSignature) {
  const Bytes good = signedArm(key1_, kNow);
  // 8 fingerprint, seq 8, utime 8, action 1, key id 4, sender 4, timestamp 8, mac 32.
  ASSERT_EQ(good.size(), 8u + 8 + 8 + 1 + 4 + 4 + 8 + 32);
  int bad_signature = 0;
  for (std::size_t byte = 0; byte < good.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      Receiver r(ringOf({key1_}));
      Bytes b = good;
      b[byte] ^= static_cast<std::uint8_t>(1u << bit);
      const AuthOutcome a = r.feed(b);
      ASSERT_NE(a, AuthOutcome::kAccepted) << "byte " << byte << " bit " << bit;
      EXPECT_EQ(r.rx.armRequests() + r.rx.disarmRequests(), 0);
      const bool key_id = byte >= 25 && byte < 29;
      if (byte < 8)
        EXPECT_EQ(a, AuthOutcome::kMalformed);  // another type's fingerprint
      else if (key_id)
        EXPECT_EQ(a, AuthOutcome::kUnknownKey);
      else
        EXPECT_EQ(a, AuthOutcome::kBadSignature) << "byte " << byte << " bit " << bit;
      bad_signature += a == AuthOutcome::kBadSignature;
    }
  }
  EXPECT_EQ(bad_signature, 8 * (static_cast<int>(good.size()) - 8 - 4));
}

TEST_F(CommandAuthTest, UnsignedForeignAndUnknownKeysAreRejected) {
  Receiver r(ringOf({key1_}));
  biped_lcm::arm_command_t m{};
  m.action = biped_lcm::arm_command_t::ACTION_DISARM;
  Bytes b(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  EXPECT_EQ(r.feed(b), AuthOutcome::kUnknownKey);  // unsigned: key id 0, no MAC
  m.auth.key_id = 1;
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  EXPECT_EQ(r.feed(b), AuthOutcome::kBadSignature);                              // the right key id, no MAC
  EXPECT_EQ(r.feed(Bytes(b.begin(), b.begin() + 25)), AuthOutcome::kMalformed);  // the old, unsigned size
  Bytes longer = b;
  longer.push_back(0);
  EXPECT_EQ(r.feed(longer), AuthOutcome::kMalformed);
  EXPECT_EQ(r.feed(signedArm(generateOperatorKey(1), kNow)), AuthOutcome::kBadSignature);  // a foreign key, same id
  EXPECT_EQ(r.feed(signedArm(generateOperatorKey(99), kNow)), AuthOutcome::kUnknownKey);
  EXPECT_EQ(r.feed(signedArm(key1_, kNow, biped_lcm::arm_command_t::ACTION_ARM, 1, "OTHER_ROBOT_ARM")),
            AuthOutcome::kBadSignature);  // signed for another channel
  Receiver keyless(OperatorKeyRing{});
  EXPECT_EQ(keyless.feed(signedArm(key1_, kNow)), AuthOutcome::kUnknownKey);  // no key file: nothing is accepted
  EXPECT_EQ(r.rx.armRequests() + r.rx.disarmRequests() + keyless.rx.armRequests(), 0);
  EXPECT_EQ(r.rx.commands().rejected(), 7);
}

TEST_F(CommandAuthTest, TimestampsOutsideTheWindowAreRejected) {
  Receiver r(ringOf({key1_}), AuthWindow{1000000, 500000, 0});
  EXPECT_EQ(r.feed(signedArm(key1_, kNow + 500001)), AuthOutcome::kTooFarAhead);
  EXPECT_EQ(r.feed(signedArm(key1_, kNow - 1000001)), AuthOutcome::kTooOld);
  EXPECT_EQ(r.feed(signedArm(key1_, kNow + 500000)), AuthOutcome::kAccepted);
  // A far-future command never poisons the sender's window: the next genuine one still passes.
  EXPECT_EQ(r.feed(signedArm(key1_, kNow + 3'600'000'000)), AuthOutcome::kTooFarAhead);
  EXPECT_EQ(r.feed(signedArm(key1_, kNow + 500001), kNow + 100), AuthOutcome::kAccepted);
}

TEST_F(CommandAuthTest, ReplayWindowsArePerSenderAndTheTableIsBounded) {
  Receiver r(ringOf({key1_}));
  EXPECT_EQ(r.feed(signedArm(key1_, kNow, 1, 1)), AuthOutcome::kAccepted);
  EXPECT_EQ(r.feed(signedArm(key1_, kNow - 10, 1, 2)), AuthOutcome::kAccepted);  // another sender, its own clock
  EXPECT_EQ(r.feed(signedArm(key1_, kNow - 5, 1, 1)), AuthOutcome::kReplay);
  for (int s = 3; s <= MessageVerifier::kMaxSenders; ++s)
    EXPECT_EQ(r.feed(signedArm(key1_, kNow, 1, s)), AuthOutcome::kAccepted);
  EXPECT_EQ(r.feed(signedArm(key1_, kNow, 1, 1000)), AuthOutcome::kSenderTableFull);
  EXPECT_EQ(r.feed(signedArm(key1_, kNow + 1, 1, 1)), AuthOutcome::kAccepted);  // known senders go on
}

TEST_F(CommandAuthTest, RotationAcceptsBothKeysThenOnlyTheNewOne) {
  const OperatorKey key2 = generateOperatorKey(2);
  Receiver during(ringOf({key1_, key2}));
  EXPECT_EQ(during.feed(signedArm(key1_, kNow)), AuthOutcome::kAccepted);
  EXPECT_EQ(during.feed(signedArm(key2, kNow + 1)), AuthOutcome::kAccepted);
  EXPECT_EQ(during.feed(signedArm(key1_, kNow + 2)), AuthOutcome::kAccepted);  // one window per sender, any key
  EXPECT_EQ(during.rx.armRequests(), 3);
  Receiver after(ringOf({key2}));
  EXPECT_EQ(after.feed(signedArm(key1_, kNow + 3)), AuthOutcome::kUnknownKey);
  EXPECT_EQ(after.feed(signedArm(key2, kNow + 4)), AuthOutcome::kAccepted);
}

TEST_F(CommandAuthTest, CheckingAllocatesNothing) {
  Receiver r(ringOf({key1_}));
  std::vector<Bytes> msgs;
  for (int i = 0; i < 200; ++i) msgs.push_back(signedArm(key1_, kNow + i));
  Bytes flipped = msgs[0];
  flipped[20] ^= 1;
  test::AllocationScope scope;
  for (const Bytes& b : msgs) {
    r.rx.handleArm(b.data(), static_cast<std::uint32_t>(b.size()), kNow);
    r.rx.handleArm(b.data(), static_cast<std::uint32_t>(b.size()), kNow);  // replay
    r.rx.handleArm(flipped.data(), static_cast<std::uint32_t>(flipped.size()), kNow);
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(r.rx.commands().count(AuthOutcome::kAccepted), 200);
  EXPECT_EQ(r.rx.commands().count(AuthOutcome::kReplay), 200);
  EXPECT_EQ(r.rx.commands().count(AuthOutcome::kBadSignature), 200);
}

// The state stream: with a key, only states signed with it reach the validator; a forged
// plausible successor (seq + 1, utime + 1 ms), which the validator alone takes, is dropped.
biped_lcm::robot_state_t plausibleState(std::int64_t seq) {
  const GaitParameters& g = gains::kGaits[0];
  biped_lcm::robot_state_t s{};
  s.seq = seq;
  s.utime = 1000 * seq;
  const int order[kNumPhysicalJoints] = {kStanceHip, kStanceKnee, kSwingHip, kSwingKnee, kShoulder, kElbow};
  for (int j = 0; j < kNumPhysicalJoints; ++j) s.joint_position[j] = g.fixed_point[order[j]];
  s.has_joint_velocity = true;
  s.imu_pitch = g.fixed_point[kTorsoPitch];
  s.foot_contact[0] = true;
  return s;
}

Bytes encodeState(biped_lcm::robot_state_t s, const OperatorKey* key) {
  Bytes b(512);
  if (key == nullptr)
    b.resize(static_cast<std::size_t>(s.encode(b.data(), 0, static_cast<int>(b.size()))));
  else
    b.resize(static_cast<std::size_t>(
        signMessage(s, *key, 1000, realtimeUs(), "STATE", b.data(), static_cast<int>(b.size()))));
  return b;
}

TEST_F(CommandAuthTest, WithAKeyOnlySignedStatesReachTheValidator) {
  Receiver unkeyed(OperatorKeyRing{});
  Receiver keyed(ringOf({key1_}));
  const OperatorKey other = generateOperatorKey(1);
  for (Receiver* r : {&unkeyed, &keyed}) {
    const OperatorKey* key = r == &keyed ? &key1_ : nullptr;
    for (int seq = 1; seq <= 3; ++seq) {
      const Bytes b = encodeState(plausibleState(seq), key);
      r->rx.handle(b.data(), static_cast<std::uint32_t>(b.size()), 0);
    }
    const Bytes forged = encodeState(plausibleState(4), nullptr);  // the attacker's successor, unsigned
    r->rx.handle(forged.data(), static_cast<std::uint32_t>(forged.size()), 0);
    const Bytes foreign = encodeState(plausibleState(4), &other);  // signed with another key
    r->rx.handle(foreign.data(), static_cast<std::uint32_t>(foreign.size()), 0);
  }
  // Without a key the forged successor is taken (and the foreign-key copy is a repeated seq).
  EXPECT_EQ(unkeyed.validator.accepted(), 4);
  EXPECT_EQ(unkeyed.validator.drops(DropReason::kRepeatedSeq), 1);
  EXPECT_FALSE(unkeyed.rx.statesSigned());
  // With the key: both dropped as unauthenticated, by reason; the genuine stream goes on.
  EXPECT_EQ(keyed.validator.accepted(), 3);
  EXPECT_EQ(keyed.validator.drops(DropReason::kUnauthenticated), 2);
  EXPECT_EQ(keyed.rx.stateAuth().count(AuthOutcome::kUnknownKey), 1);
  EXPECT_EQ(keyed.rx.stateAuth().count(AuthOutcome::kBadSignature), 1);
  const Bytes next = encodeState(plausibleState(4), &key1_);
  keyed.rx.handle(next.data(), static_cast<std::uint32_t>(next.size()), 0);
  EXPECT_EQ(keyed.validator.accepted(), 4);
  // Checking a state allocates nothing either.
  std::vector<Bytes> states;
  for (int seq = 5; seq < 105; ++seq) states.push_back(encodeState(plausibleState(seq), &key1_));
  test::AllocationScope scope;
  for (const Bytes& b : states) keyed.rx.handle(b.data(), static_cast<std::uint32_t>(b.size()), 0);
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(keyed.validator.accepted(), 104);
}

// Key files: written 0600, read back; refused when the group or others may read or write them.
class KeyFileTest : public CommandAuthTest {
 protected:
  void SetUp() override {
    CommandAuthTest::SetUp();
    char tmpl[] = "/tmp/biped-keyfile-XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
    path_ = dir_ + "/operator.key";
  }
  void TearDown() override {
    std::remove(path_.c_str());
    ::rmdir(dir_.c_str());
  }
  std::string dir_, path_;
};

TEST_F(KeyFileTest, WrittenWithMode0600AndReadBack) {
  std::string error;
  ASSERT_TRUE(writeOperatorKeys(path_, ringOf({key1_}), false, error)) << error;
  struct stat st {};
  ASSERT_EQ(stat(path_.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  EXPECT_FALSE(writeOperatorKeys(path_, ringOf({key1_}), false, error));  // never replaced by accident
  OperatorKeyRing read;
  ASSERT_EQ(readOperatorKeys(path_, read, error), KeyFileStatus::kOk) << error;
  ASSERT_EQ(read.count, 1);
  EXPECT_EQ(read.keys[0].id, 1);
  EXPECT_EQ(read.keys[0].bytes, key1_.bytes);
  // Rotation: two keys in one file, both read.
  ASSERT_TRUE(writeOperatorKeys(path_, ringOf({key1_, generateOperatorKey(2)}), true, error)) << error;
  ASSERT_EQ(readOperatorKeys(path_, read, error), KeyFileStatus::kOk) << error;
  EXPECT_EQ(read.count, 2);
  EXPECT_NE(read.find(2), nullptr);
}

TEST_F(KeyFileTest, GroupOrWorldAccessibleFilesAreRefused) {
  std::string error;
  ASSERT_TRUE(writeOperatorKeys(path_, ringOf({key1_}), false, error)) << error;
  OperatorKeyRing read;
  for (const mode_t mode : {0640, 0604, 0620, 0602, 0644, 0666}) {
    ASSERT_EQ(chmod(path_.c_str(), mode), 0);
    EXPECT_EQ(readOperatorKeys(path_, read, error), KeyFileStatus::kError) << std::oct << mode;
    EXPECT_NE(error.find("refusing"), std::string::npos) << error;
    EXPECT_EQ(read.count, 0);
  }
  ASSERT_EQ(chmod(path_.c_str(), 0400), 0);
  EXPECT_EQ(readOperatorKeys(path_, read, error), KeyFileStatus::kOk) << error;
  EXPECT_EQ(readOperatorKeys(dir_ + "/none", read, error), KeyFileStatus::kMissing);
}

TEST_F(KeyFileTest, MalformedFilesAreRefused) {
  const std::string hex(64, 'a');
  for (const std::string& text : {std::string("# only a comment\n"), "1 " + hex.substr(2) + "\n", "1 " + hex + " x\n",
                                  "1 " + hex + "\n1 " + hex + "\n", "1 " + hex + "\n2 " + hex + "\n3 " + hex + "\n",
                                  "-1 " + hex + "\n", "1 " + std::string(64, 'g') + "\n"}) {
    { std::ofstream(path_) << text; }
    ASSERT_EQ(chmod(path_.c_str(), 0600), 0);
    OperatorKeyRing read;
    std::string error;
    EXPECT_EQ(readOperatorKeys(path_, read, error), KeyFileStatus::kError) << text;
  }
}

// The firmware process itself: a readable key file is a clear error and exit code 1, before any
// bus is opened (memq:// all the same, so a regression could never reach the network).
TEST_F(KeyFileTest, TheFirmwareRefusesAWorldReadableKeyFile) {
  std::string error;
  ASSERT_TRUE(writeOperatorKeys(path_, ringOf({key1_}), false, error)) << error;
  ASSERT_EQ(chmod(path_.c_str(), 0644), 0);
  const std::string log = dir_ + "/stderr";
  const std::string cmd = std::string(FIRMWARE_BIN) + " --lcm-url memq:// --duration 0.05 --key-file " + path_ +
                          " 2> " + log + " > /dev/null";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 1);
  std::ifstream in(log);
  std::string text, line;
  while (std::getline(in, line)) text += line + "\n";
  std::remove(log.c_str());
  EXPECT_NE(text.find("has mode 0644"), std::string::npos) << text;
  EXPECT_NE(text.find("chmod 600"), std::string::npos) << text;
  // A missing --key-file is an error too (a missing default file is not: every command is then rejected).
  const int rc2 = std::system((std::string(FIRMWARE_BIN) + " --lcm-url memq:// --duration 0.05 --key-file " + dir_ +
                               "/none 2> /dev/null > /dev/null")
                                  .c_str());
  ASSERT_TRUE(WIFEXITED(rc2));
  EXPECT_EQ(WEXITSTATUS(rc2), 1);
}

}  // namespace
}  // namespace biped
