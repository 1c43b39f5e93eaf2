// foreign-command: a publisher on the bus without the operator's key (issue 25). It listens on ARM
// for --capture-s seconds, keeping every message it sees (the genuine operator's signed requests),
// then replays what it captured (as is, then with one bit flipped) and publishes --count of each
// forgery below, 20 ms apart, and prints one JSON line: how many it
// sent of each kind and the rejection the firmware must count for each.
//   unsigned      an ARM whose envelope is all zeros (key id 0, no MAC)        -> unknown_key
//   old_format    an ARM cut to the size of the unsigned message before signing -> malformed
//   zero_mac      a DISARM with the genuine key id and a MAC of zeros          -> bad_signature
//   foreign_key   a DISARM signed with the publisher's own key, same key id    -> bad_signature
//   foreign_id    a DISARM signed with the publisher's own key id 99           -> unknown_key
//   future        an ARM signed with its own key, timestamp 1 hour ahead        -> bad_signature
//   replay        each captured genuine message, byte for byte                 -> replay
//   flip_action   each captured message with one bit of its action flipped     -> bad_signature
//   flip_time     each captured message with timestamp bit 20 flipped          -> bad_signature
// Usage: foreign-command [--lcm-url URL] [--channel-prefix P] [--capture-s S] [--count N]
// Exit code 0 when everything was published, 1 otherwise.
#include <lcm/lcm.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "transport/message_auth.h"
#include "biped_lcm/arm_command_t.hpp"
#include "channels.h"
#include "common/cli_args.h"
#include "transport/lcm_bus.h"

namespace {

using Bytes = std::vector<std::uint8_t>;

void onArm(const lcm_recv_buf_t* rbuf, const char*, void* user) {
  const auto* p = static_cast<const std::uint8_t*>(rbuf->data);
  static_cast<std::vector<Bytes>*>(user)->emplace_back(p, p + rbuf->data_size);
}

// Offsets in an encoded arm_command_t: 8 fingerprint, seq 8, utime 8, action 1, then the
// envelope: key id 4, sender id 4, timestamp 8 (big-endian), mac 32.
constexpr std::size_t kActionOffset = 24, kTimestampOffset = 33;

}  // namespace

int main(int argc, char** argv) {
  using namespace biped;
  cli::Args args({{"lcm-url", true, "LCM bus", "URL"},
                  {"channel-prefix", true, "prefix of every channel name", "P"},
                  {"capture-s", true, "listen this long first (default 1)", "S"},
                  {"count", true, "of each forgery (default 5)", "N"},
                  {"help", false, "show this help", ""}});
  double capture_s = 1, count = 5;
  if (!args.parse(argc, argv) || !args.number("capture-s", 1, capture_s) || !args.number("count", 5, count)) {
    std::fprintf(stderr, "foreign-command: %s\n", args.error().c_str());
    return cli::kExitUsage;
  }
  if (!initCrypto()) return 1;
  const std::string url = args.string("lcm-url", channels::kDefaultUrl);
  const std::string channel = args.string("channel-prefix") + channels::kArm;
  lcm_t* lcm = openLcmBus(url.c_str());
  if (lcm == nullptr) return 1;
  std::vector<Bytes> captured;
  lcm_subscription_t* sub = lcm_subscribe(lcm, channel.c_str(), &onArm, &captured);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(capture_s);
  while (std::chrono::steady_clock::now() < until) lcm_handle_timeout(lcm, 20);
  lcm_unsubscribe(lcm, sub);

  const OperatorKey own = generateOperatorKey(1), own99 = generateOperatorKey(99);
  const int n = static_cast<int>(count);
  int failures = 0, sent = 0;
  auto publish = [&](const Bytes& b) {
    if (lcm_publish(lcm, channel.c_str(), b.data(), static_cast<unsigned>(b.size())) != 0) ++failures;
    ++sent;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  };
  auto encode = [](biped_lcm::arm_command_t& m) {
    Bytes b(static_cast<std::size_t>(m.getEncodedSize()));
    m.encode(b.data(), 0, static_cast<int>(b.size()));
    return b;
  };
  auto sign = [&](std::int8_t action, const OperatorKey& key, std::int64_t ts) {
    biped_lcm::arm_command_t m{};
    m.action = action;
    Bytes b(256);
    const int len = signMessage(m, key, 7, ts, channel.c_str(), b.data(), static_cast<int>(b.size()));
    b.resize(static_cast<std::size_t>(len));
    return b;
  };
  const std::int8_t kArm = biped_lcm::arm_command_t::ACTION_ARM, kDisarm = biped_lcm::arm_command_t::ACTION_DISARM;
  for (const Bytes& c : captured) publish(c);  // replay
  for (const Bytes& c : captured) {
    Bytes b = c;
    if (b.size() > kActionOffset) b[kActionOffset] ^= 0x02;  // flip_action
    publish(b);
  }
  for (const Bytes& c : captured) {
    Bytes b = c;
    if (b.size() > kTimestampOffset + 5) b[kTimestampOffset + 5] ^= 0x10;  // flip_time: bit 20 of the big-endian int64
    publish(b);
  }
  for (int i = 0; i < n; ++i) {
    biped_lcm::arm_command_t m{};
    m.action = kArm;
    publish(encode(m));  // unsigned
    Bytes old = encode(m);
    old.resize(8 + 8 + 8 + 1);
    publish(old);  // old_format
    m.action = kDisarm;
    m.auth.key_id = 1;
    m.auth.sender_id = 1;
    m.auth.timestamp_us = realtimeUs();
    publish(encode(m));  // zero_mac
    publish(sign(kDisarm, own, realtimeUs()));           // foreign_key
    publish(sign(kDisarm, own99, realtimeUs()));         // foreign_id
    publish(sign(kArm, own, realtimeUs() + 3600000000LL));  // future
  }
  const int k = static_cast<int>(captured.size());
  std::printf("{\"sent\": %d, \"captured\": %d, \"expected\": {\"unknown_key\": %d, \"malformed\": %d, "
              "\"bad_signature\": %d, \"replay\": %d}}\n",
              sent, k, 2 * n, n, 3 * n + 2 * k, k);
  lcm_destroy(lcm);
  return failures ? 1 : 0;
}
