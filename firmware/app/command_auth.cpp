#include "app/command_auth.h"

#include <sodium.h>
#include <time.h>

namespace biped {

static_assert(kMacBytes == crypto_auth_hmacsha512256_BYTES, "MAC size is crypto_auth's");

const char* commandAuthName(CommandAuth a) {
  switch (a) {
    case CommandAuth::kAccepted: return "accepted";
    case CommandAuth::kMalformed: return "malformed";
    case CommandAuth::kUnknownKey: return "unknown_key";
    case CommandAuth::kBadSignature: return "bad_signature";
    case CommandAuth::kReplay: return "replay";
    case CommandAuth::kTooOld: return "too_old";
    case CommandAuth::kTooFarAhead: return "too_far_ahead";
    case CommandAuth::kSenderTableFull: return "sender_table_full";
    case CommandAuth::kBadAction: return "bad_action";
  }
  return "?";
}

std::int64_t realtimeUs() {
  timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000LL + ts.tv_nsec / 1000;
}

void commandMac(const OperatorKey& key, const char* channel, const std::uint8_t* body, std::size_t size,
                std::uint8_t mac[kMacBytes]) {
  crypto_auth_hmacsha512256_state st;
  crypto_auth_hmacsha512256_init(&st, key.bytes.data(), key.bytes.size());
  const std::uint8_t zero = 0;
  crypto_auth_hmacsha512256_update(&st, reinterpret_cast<const unsigned char*>(channel), std::strlen(channel));
  crypto_auth_hmacsha512256_update(&st, &zero, 1);
  crypto_auth_hmacsha512256_update(&st, body, size);
  crypto_auth_hmacsha512256_final(&st, mac);
  sodium_memzero(&st, sizeof st);
}

std::int64_t CommandVerifier::rejected() const {
  std::int64_t n = 0;
  for (int i = 1; i < kNumCommandAuth; ++i) n += counts_[i].load(std::memory_order_relaxed);
  return n;
}

CommandAuth CommandVerifier::check(const std::uint8_t* data, std::uint32_t size, const char* channel,
                                   std::int32_t key_id, std::int32_t sender_id, std::int64_t timestamp_us,
                                   std::int64_t now_us) {
  const OperatorKey* key = keys_.find(key_id);
  if (key == nullptr) return CommandAuth::kUnknownKey;
  std::uint8_t expected[kMacBytes];
  commandMac(*key, channel, data, size - kMacBytes, expected);
  const bool authentic = crypto_verify_32(expected, data + size - kMacBytes) == 0;  // constant time
  if (!authentic) return CommandAuth::kBadSignature;
  // Authentic from here: only now may the timestamp and the sender table be trusted.
  if (timestamp_us > now_us + window_.ahead_us) return CommandAuth::kTooFarAhead;
  if (timestamp_us < now_us - window_.behind_us || timestamp_us < window_.not_before_us) return CommandAuth::kTooOld;
  for (int i = 0; i < sender_count_; ++i) {
    if (senders_[i].id != sender_id) continue;
    if (timestamp_us <= senders_[i].last_us) return CommandAuth::kReplay;
    senders_[i].last_us = timestamp_us;
    return CommandAuth::kAccepted;
  }
  if (sender_count_ == kMaxSenders) return CommandAuth::kSenderTableFull;
  senders_[sender_count_++] = {sender_id, timestamp_us};
  return CommandAuth::kAccepted;
}

}  // namespace biped
