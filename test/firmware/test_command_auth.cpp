// Signed operator commands (issue 25) without a network: the firmware's receiver acts only on
// ARM/DISARM signed with a key it holds, newer than the sender's last and within its clock window;
// a replay, any bit changed, an unknown key id or a foreign key is rejected and counted by reason;
// two keys are accepted during a rotation; key files that others may read are refused; checking
// allocates nothing.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "app/command_auth.h"
#include "app/lcm_io.h"
#include "app/operator_key.h"
#include "biped_lcm/arm_command_t.hpp"
#include "support/allocation_counter.h"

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
  b.resize(static_cast<std::size_t>(signCommand(m, key, sender, ts, channel, b.data(), static_cast<int>(b.size()))));
  return b;
}

struct Receiver {
  StateMailbox<ReceivedState> mailbox;
  InputValidator validator;
  LcmStateReceiver rx{mailbox, validator};
  explicit Receiver(const OperatorKeyRing& keys, CommandWindow w = {}) { rx.configureCommands(keys, w, kChannel); }
  CommandAuth feed(const Bytes& b, std::int64_t now = kNow) {
    const CommandVerifier& v = rx.commands();
    std::int64_t before[kNumCommandAuth];
    for (int a = 0; a < kNumCommandAuth; ++a) before[a] = v.count(static_cast<CommandAuth>(a));
    rx.handleArm(b.data(), static_cast<std::uint32_t>(b.size()), now);
    for (int a = 0; a < kNumCommandAuth; ++a)
      if (v.count(static_cast<CommandAuth>(a)) != before[a]) return static_cast<CommandAuth>(a);
    ADD_FAILURE() << "no outcome counted";
    return CommandAuth::kAccepted;
  }
};

class CommandAuthTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(initCrypto()); }
  OperatorKey key1_ = generateOperatorKey(1);
};

TEST_F(CommandAuthTest, SignedArmAndDisarmAreActedOn) {
  Receiver r(ringOf({key1_}));
  EXPECT_EQ(r.feed(signedArm(key1_, kNow)), CommandAuth::kAccepted);
  EXPECT_EQ(r.rx.armRequests(), 1);
  EXPECT_EQ(r.feed(signedArm(key1_, kNow + 1, biped_lcm::arm_command_t::ACTION_DISARM)), CommandAuth::kAccepted);
  EXPECT_EQ(r.rx.disarmRequests(), 1);
  // Authentic but not a command: counted as such, never acted on.
  EXPECT_EQ(r.feed(signedArm(key1_, kNow + 2, 7)), CommandAuth::kBadAction);
  EXPECT_EQ(r.rx.armRequests() + r.rx.disarmRequests(), 2);
  EXPECT_EQ(r.rx.commands().count(CommandAuth::kAccepted), 2);
}

TEST_F(CommandAuthTest, ARecordedArmReplayedLaterIsRejectedAsAReplay) {
  Receiver r(ringOf({key1_}));
  const Bytes recorded = signedArm(key1_, kNow);
  ASSERT_EQ(r.feed(recorded), CommandAuth::kAccepted);
  EXPECT_EQ(r.feed(recorded, kNow + 200000), CommandAuth::kReplay);  // 0.2 s later, byte for byte
  EXPECT_EQ(r.feed(signedArm(key1_, kNow - 1), kNow + 200000), CommandAuth::kReplay);  // older than the last
  EXPECT_EQ(r.rx.armRequests(), 1);
  // Much later it is outside the window; and a firmware started after it was signed refuses it.
  EXPECT_EQ(r.feed(recorded, kNow + 5'000'000), CommandAuth::kTooOld);
  Receiver restarted(ringOf({key1_}), CommandWindow{1000000, 1000000, kNow + 100});
  EXPECT_EQ(restarted.feed(recorded, kNow + 200), CommandAuth::kTooOld);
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
      const CommandAuth a = r.feed(b);
      ASSERT_NE(a, CommandAuth::kAccepted) << "byte " << byte << " bit " << bit;
      EXPECT_EQ(r.rx.armRequests() + r.rx.disarmRequests(), 0);
      const bool key_id = byte >= 25 && byte < 29;
      if (byte < 8) EXPECT_EQ(a, CommandAuth::kMalformed);  // another type's fingerprint
      else if (key_id) EXPECT_EQ(a, CommandAuth::kUnknownKey);
      else EXPECT_EQ(a, CommandAuth::kBadSignature) << "byte " << byte << " bit " << bit;
      bad_signature += a == CommandAuth::kBadSignature;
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
  EXPECT_EQ(r.feed(b), CommandAuth::kUnknownKey);  // unsigned: key id 0, no MAC
  m.auth.key_id = 1;
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  EXPECT_EQ(r.feed(b), CommandAuth::kBadSignature);  // the right key id, no MAC
  EXPECT_EQ(r.feed(Bytes(b.begin(), b.begin() + 25)), CommandAuth::kMalformed);  // the old, unsigned size
  Bytes longer = b;
  longer.push_back(0);
  EXPECT_EQ(r.feed(longer), CommandAuth::kMalformed);
  EXPECT_EQ(r.feed(signedArm(generateOperatorKey(1), kNow)), CommandAuth::kBadSignature);  // a foreign key, same id
  EXPECT_EQ(r.feed(signedArm(generateOperatorKey(99), kNow)), CommandAuth::kUnknownKey);
  EXPECT_EQ(r.feed(signedArm(key1_, kNow, biped_lcm::arm_command_t::ACTION_ARM, 1, "OTHER_ROBOT_ARM")),
            CommandAuth::kBadSignature);  // signed for another channel
  Receiver keyless(OperatorKeyRing{});
  EXPECT_EQ(keyless.feed(signedArm(key1_, kNow)), CommandAuth::kUnknownKey);  // no key file: nothing is accepted
  EXPECT_EQ(r.rx.armRequests() + r.rx.disarmRequests() + keyless.rx.armRequests(), 0);
  EXPECT_EQ(r.rx.commands().rejected(), 7);
}

TEST_F(CommandAuthTest, TimestampsOutsideTheWindowAreRejected) {
  Receiver r(ringOf({key1_}), CommandWindow{1000000, 500000, 0});
  EXPECT_EQ(r.feed(signedArm(key1_, kNow + 500001)), CommandAuth::kTooFarAhead);
  EXPECT_EQ(r.feed(signedArm(key1_, kNow - 1000001)), CommandAuth::kTooOld);
  EXPECT_EQ(r.feed(signedArm(key1_, kNow + 500000)), CommandAuth::kAccepted);
  // A far-future command never poisons the sender's window: the next genuine one still passes.
  EXPECT_EQ(r.feed(signedArm(key1_, kNow + 3'600'000'000)), CommandAuth::kTooFarAhead);
  EXPECT_EQ(r.feed(signedArm(key1_, kNow + 500001), kNow + 100), CommandAuth::kAccepted);
}

TEST_F(CommandAuthTest, ReplayWindowsArePerSenderAndTheTableIsBounded) {
  Receiver r(ringOf({key1_}));
  EXPECT_EQ(r.feed(signedArm(key1_, kNow, 1, 1)), CommandAuth::kAccepted);
  EXPECT_EQ(r.feed(signedArm(key1_, kNow - 10, 1, 2)), CommandAuth::kAccepted);  // another sender, its own clock
  EXPECT_EQ(r.feed(signedArm(key1_, kNow - 5, 1, 1)), CommandAuth::kReplay);
  for (int s = 3; s <= CommandVerifier::kMaxSenders; ++s) EXPECT_EQ(r.feed(signedArm(key1_, kNow, 1, s)), CommandAuth::kAccepted);
  EXPECT_EQ(r.feed(signedArm(key1_, kNow, 1, 1000)), CommandAuth::kSenderTableFull);
  EXPECT_EQ(r.feed(signedArm(key1_, kNow + 1, 1, 1)), CommandAuth::kAccepted);  // known senders go on
}

TEST_F(CommandAuthTest, RotationAcceptsBothKeysThenOnlyTheNewOne) {
  const OperatorKey key2 = generateOperatorKey(2);
  Receiver during(ringOf({key1_, key2}));
  EXPECT_EQ(during.feed(signedArm(key1_, kNow)), CommandAuth::kAccepted);
  EXPECT_EQ(during.feed(signedArm(key2, kNow + 1)), CommandAuth::kAccepted);
  EXPECT_EQ(during.feed(signedArm(key1_, kNow + 2)), CommandAuth::kAccepted);  // one window per sender, any key
  EXPECT_EQ(during.rx.armRequests(), 3);
  Receiver after(ringOf({key2}));
  EXPECT_EQ(after.feed(signedArm(key1_, kNow + 3)), CommandAuth::kUnknownKey);
  EXPECT_EQ(after.feed(signedArm(key2, kNow + 4)), CommandAuth::kAccepted);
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
  EXPECT_EQ(r.rx.commands().count(CommandAuth::kAccepted), 200);
  EXPECT_EQ(r.rx.commands().count(CommandAuth::kReplay), 200);
  EXPECT_EQ(r.rx.commands().count(CommandAuth::kBadSignature), 200);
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
  struct stat st{};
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
  const std::string cmd = std::string(FIRMWARE_BIN) + " --lcm-url memq:// --duration 0.05 --key-file " + path_ + " 2> " + log +
                          " > /dev/null";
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
                               "/none 2> /dev/null > /dev/null").c_str());
  ASSERT_TRUE(WIFEXITED(rc2));
  EXPECT_EQ(WEXITSTATUS(rc2), 1);
}

}  // namespace
}  // namespace biped
