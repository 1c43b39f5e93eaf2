// Signed messages (docs/safety.md, "Signed messages"). Every operator command (arm_command_t
// today, the walk command and any later one) and, when the firmware has a key, the robot's state
// stream end with a message_auth_t: key id, sender id, timestamp and a 32-byte MAC. The MAC is
// libsodium's crypto_auth (HMAC-SHA-512-256) with the shared key over the channel name, a zero
// byte and the encoded message without the MAC (its last 32 bytes): the type fingerprint and
// every field, the envelope's key id, sender and timestamp included.
// signMessage() fills and encodes one; MessageVerifier checks one on the receive thread with no
// heap (fixed-size decode, keys prepared at start-up, a fixed table of senders, libsodium's
// streaming HMAC on the stack) and counts every outcome.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>

#include "transport/operator_key.h"

namespace biped {

inline constexpr int kMacBytes = 32;  // crypto_auth_hmacsha512256_BYTES (checked in the .cpp)

// Outcomes, in the order of loop_timing_t's AUTH_* constants.
enum class AuthOutcome : int {
  kAccepted = 0,
  kMalformed,        // does not decode as the type with exactly its size (e.g. an unsigned, old-format ARM)
  kUnknownKey,       // key id not in the firmware's key file (an unsigned message has key id 0)
  kBadSignature,     // the MAC does not match (no key, a wrong key, or any bit changed)
  kReplay,           // timestamp not newer than this sender's last accepted message (commands)
  kTooOld,           // older than the window behind the firmware's clock, or from before it started
  kTooFarAhead,      // newer than the window ahead of the firmware's clock
  kSenderTableFull,  // a valid command from a new sender id when kMaxSenders are already known
  kBadAction,        // authentic, but its content is not a command (counted by the receiver)
};
inline constexpr int kNumAuthOutcomes = 9;
const char* authOutcomeName(AuthOutcome a);

// An operator key with libsodium's HMAC state after the key (the inner and outer pads hashed
// once, at start-up, instead of per message).
struct PreparedKey {
  std::int32_t id = 0;
  alignas(16) std::array<std::uint8_t, 416> state{};  // crypto_auth_hmacsha512256_state
};
PreparedKey prepareKey(const OperatorKey& key);

// The MAC of a message: HMAC-SHA-512-256(key, channel || 0x00 || body[0, size)).
void messageMac(const PreparedKey& key, const char* channel, const std::uint8_t* body, std::size_t size,
                std::uint8_t mac[kMacBytes]);

// CLOCK_REALTIME in microseconds: the messages' timestamps (an operator's laptop and the robot
// share wall time through NTP, not a monotonic clock).
std::int64_t realtimeUs();

// Fills msg.auth (key id, sender id, timestamp, MAC) and encodes msg into buf: the encoded size,
// or -1 if buf is too small. Msg must end with a message_auth_t named auth.
template <typename Msg>
int signMessage(Msg& msg, const PreparedKey& key, std::int32_t sender_id, std::int64_t timestamp_us,
                const char* channel, std::uint8_t* buf, int capacity) {
  msg.auth.key_id = key.id;
  msg.auth.sender_id = sender_id;
  msg.auth.timestamp_us = timestamp_us;
  std::memset(msg.auth.mac, 0, sizeof msg.auth.mac);
  const int n = msg.encode(buf, 0, capacity);
  if (n < kMacBytes) return -1;
  messageMac(key, channel, buf, static_cast<std::size_t>(n - kMacBytes), buf + n - kMacBytes);
  std::memcpy(msg.auth.mac, buf + n - kMacBytes, kMacBytes);
  return n;
}
template <typename Msg>
int signMessage(Msg& msg, const OperatorKey& key, std::int32_t sender_id, std::int64_t timestamp_us,
                const char* channel, std::uint8_t* buf, int capacity) {
  return signMessage(msg, prepareKey(key), sender_id, timestamp_us, channel, buf, capacity);
}

struct AuthWindow {
  std::int64_t behind_us = 1000000;  // accepted up to this much older than the firmware's clock
  std::int64_t ahead_us = 1000000;   // and up to this much newer
  std::int64_t not_before_us = 0;    // and never from before this (the firmware's start)
};

class MessageVerifier {
 public:
  static constexpr int kMaxSenders = 16;
  // Replay: kPerSender (commands) wants each sender's timestamps strictly increasing; kNone
  // (states) leaves ordering to the input validator, which sees seq and utime, now authenticated.
  enum class Replay { kPerSender, kNone };

  void configure(const OperatorKeyRing& keys, const AuthWindow& window, Replay replay = Replay::kPerSender);
  int keyCount() const { return key_count_; }

  // Decodes and checks one raw message (received on channel at now_us, CLOCK_REALTIME); counts
  // the outcome. msg is filled when it decodes; act on it only when kAccepted is returned.
  template <typename Msg>
  AuthOutcome verify(const void* data, std::uint32_t size, const char* channel, std::int64_t now_us, Msg& msg) {
    const int used = msg.decode(data, 0, static_cast<int>(size));
    const AuthOutcome a = used >= 0 && static_cast<std::uint32_t>(used) == size
                              ? checkDecoded(data, size, channel, now_us, msg)
                              : AuthOutcome::kMalformed;
    record(a);
    return a;
  }
  // The check of a message already decoded from data (exactly size bytes); not counted.
  template <typename Msg>
  AuthOutcome checkDecoded(const void* data, std::uint32_t size, const char* channel, std::int64_t now_us,
                           const Msg& msg) {
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    // The envelope must be the message's last field: its MAC, the last kMacBytes bytes.
    if (size < kMacBytes || std::memcmp(bytes + size - kMacBytes, msg.auth.mac, kMacBytes) != 0)
      return AuthOutcome::kMalformed;
    return check(bytes, size, channel, msg.auth.key_id, msg.auth.sender_id, msg.auth.timestamp_us, now_us);
  }
  void record(AuthOutcome a) { counts_[static_cast<int>(a)].fetch_add(1, std::memory_order_relaxed); }
  // An accepted command whose content the receiver then refuses (kBadAction): moved, not added.
  void reclassify(AuthOutcome from, AuthOutcome to) {
    counts_[static_cast<int>(from)].fetch_sub(1, std::memory_order_relaxed);
    record(to);
  }
  std::int64_t count(AuthOutcome a) const { return counts_[static_cast<int>(a)].load(std::memory_order_relaxed); }
  std::int64_t rejected() const;  // every outcome but kAccepted

 private:
  // The MAC over data's first size - kMacBytes bytes against its last kMacBytes, then the window.
  AuthOutcome check(const std::uint8_t* data, std::uint32_t size, const char* channel, std::int32_t key_id,
                    std::int32_t sender_id, std::int64_t timestamp_us, std::int64_t now_us);

  std::array<PreparedKey, kMaxOperatorKeys> keys_{};
  int key_count_ = 0;
  AuthWindow window_;
  Replay replay_ = Replay::kPerSender;
  struct Sender {
    std::int32_t id;
    std::int64_t last_us;
  };
  std::array<Sender, kMaxSenders> senders_{};  // receive thread only
  int sender_count_ = 0;
  std::array<std::atomic<std::int64_t>, kNumAuthOutcomes> counts_{};
};

}  // namespace biped
