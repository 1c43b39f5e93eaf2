#include "transport/message_auth.h"

#include <sodium.h>
#include <time.h>

namespace biped {

static_assert(kMacBytes == crypto_auth_hmacsha512256_BYTES, "MAC size is crypto_auth's");
static_assert(sizeof(PreparedKey::state) == sizeof(crypto_auth_hmacsha512256_state), "HMAC state size");
static_assert(alignof(crypto_auth_hmacsha512256_state) <= 16, "HMAC state alignment");

const char* authOutcomeName(AuthOutcome a) {
  switch (a) {
    case AuthOutcome::kAccepted: return "accepted";
    case AuthOutcome::kMalformed: return "malformed";
    case AuthOutcome::kUnknownKey: return "unknown_key";
    case AuthOutcome::kBadSignature: return "bad_signature";
    case AuthOutcome::kReplay: return "replay";
    case AuthOutcome::kTooOld: return "too_old";
    case AuthOutcome::kTooFarAhead: return "too_far_ahead";
    case AuthOutcome::kSenderTableFull: return "sender_table_full";
    case AuthOutcome::kBadAction: return "bad_action";
  }
  return "?";
}

std::int64_t realtimeUs() {
  timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000LL + ts.tv_nsec / 1000;
}

PreparedKey prepareKey(const OperatorKey& key) {
  PreparedKey p;
  p.id = key.id;
  crypto_auth_hmacsha512256_state st;
  crypto_auth_hmacsha512256_init(&st, key.bytes.data(), key.bytes.size());
  std::memcpy(p.state.data(), &st, sizeof st);
  sodium_memzero(&st, sizeof st);
  return p;
}

void messageMac(const PreparedKey& key, const char* channel, const std::uint8_t* body, std::size_t size,
                std::uint8_t mac[kMacBytes]) {
  crypto_auth_hmacsha512256_state st;
  std::memcpy(&st, key.state.data(), sizeof st);
  const std::uint8_t zero = 0;
  crypto_auth_hmacsha512256_update(&st, reinterpret_cast<const unsigned char*>(channel), std::strlen(channel));
  crypto_auth_hmacsha512256_update(&st, &zero, 1);
  crypto_auth_hmacsha512256_update(&st, body, size);
  crypto_auth_hmacsha512256_final(&st, mac);
  sodium_memzero(&st, sizeof st);
}

void MessageVerifier::configure(const OperatorKeyRing& keys, const AuthWindow& window, Replay replay) {
  key_count_ = keys.count;
  for (int i = 0; i < keys.count; ++i) keys_[i] = prepareKey(keys.keys[i]);
  window_ = window;
  replay_ = replay;
}

std::int64_t MessageVerifier::rejected() const {
  std::int64_t n = 0;
  for (int i = 1; i < kNumAuthOutcomes; ++i) n += counts_[i].load(std::memory_order_relaxed);
  return n;
}

AuthOutcome MessageVerifier::check(const std::uint8_t* data, std::uint32_t size, const char* channel,
                                   std::int32_t key_id, std::int32_t sender_id, std::int64_t timestamp_us,
                                   std::int64_t now_us) {
  const PreparedKey* key = nullptr;
  for (int i = 0; i < key_count_; ++i)
    if (keys_[i].id == key_id) key = &keys_[i];
  if (key == nullptr) return AuthOutcome::kUnknownKey;
  std::uint8_t expected[kMacBytes];
  messageMac(*key, channel, data, size - kMacBytes, expected);
  const bool authentic = crypto_verify_32(expected, data + size - kMacBytes) == 0;  // constant time
  if (!authentic) return AuthOutcome::kBadSignature;
  // Authentic from here: only now may the timestamp and the sender table be trusted.
  if (timestamp_us > now_us + window_.ahead_us) return AuthOutcome::kTooFarAhead;
  if (timestamp_us < now_us - window_.behind_us || timestamp_us < window_.not_before_us) return AuthOutcome::kTooOld;
  if (replay_ == Replay::kNone) return AuthOutcome::kAccepted;
  for (int i = 0; i < sender_count_; ++i) {
    if (senders_[i].id != sender_id) continue;
    if (timestamp_us <= senders_[i].last_us) return AuthOutcome::kReplay;
    senders_[i].last_us = timestamp_us;
    return AuthOutcome::kAccepted;
  }
  if (sender_count_ == kMaxSenders) return AuthOutcome::kSenderTableFull;
  senders_[sender_count_++] = {sender_id, timestamp_us};
  return AuthOutcome::kAccepted;
}

}  // namespace biped
