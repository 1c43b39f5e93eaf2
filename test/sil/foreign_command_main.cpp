// foreign-command: a publisher on the bus without the operator's key (issue 25). It listens on ARM
// and WALK_COMMAND for --capture-s seconds, keeping every message it sees (the genuine operator's
// signed requests), then replays what it captured (as is, then with one bit flipped) and publishes
// --count of each forgery below, 20 ms apart, and prints one JSON line: how many it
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
// and on WALK_COMMAND, each asking for --speed (default 0.9 m/s):
//   walk_unsigned     a speed command with an all-zero envelope                -> unknown_key
//   walk_foreign_key  signed with the publisher's own key, same key id         -> bad_signature
//   walk_foreign_id   signed with the publisher's own key id 99                -> unknown_key
//   walk_replay       each captured genuine speed command, byte for byte       -> replay
//   walk_flip_speed   each captured one with a bit of its speed flipped        -> bad_signature
// Usage: foreign-command [--lcm-url URL] [--channel-prefix P] [--capture-s S] [--count N] [--speed M/S]
// Exit code 0 when everything was published, 1 otherwise.
#include <lcm/lcm.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "biped_lcm/arm_command_t.hpp"
#include "biped_lcm/walk_command_t.hpp"
#include "channels.h"
#include "common/cli_args.h"
#include "transport/lcm_bus.h"
#include "transport/message_auth.h"

namespace {

using Bytes = std::vector<std::uint8_t>;

void onCapture(const lcm_recv_buf_t* rbuf, const char*, void* user) {
  const auto* p = static_cast<const std::uint8_t*>(rbuf->data);
  static_cast<std::vector<Bytes>*>(user)->emplace_back(p, p + rbuf->data_size);
}

// Offsets in an encoded arm_command_t: 8 fingerprint, seq 8, utime 8, action 1, then the
// envelope: key id 4, sender id 4, timestamp 8 (big-endian), mac 32. In a walk_command_t the
// speed's 8 bytes follow utime (offset 24; 25 holds the exponent's low bits).
constexpr std::size_t kActionOffset = 24, kTimestampOffset = 33, kSpeedExponentOffset = 25;

}  // namespace

int main(int argc, char** argv) {
  using namespace biped;
  cli::Args args({{"lcm-url", true, "LCM bus", "URL"},
                  {"channel-prefix", true, "prefix of every channel name", "P"},
                  {"capture-s", true, "listen this long first (default 1)", "S"},
                  {"count", true, "of each forgery (default 5)", "N"},
                  {"speed", true, "the forged speed commands' speed (default 0.9)", "M/S"},
                  {"help", false, "show this help", ""}});
  double capture_s = 1, count = 5, speed = 0.9;
  if (!args.parse(argc, argv) || !args.number("capture-s", 1, capture_s) || !args.number("count", 5, count) ||
      !args.number("speed", 0.9, speed)) {
    std::fprintf(stderr, "foreign-command: %s\n", args.error().c_str());
    return cli::kExitUsage;
  }
  if (!initCrypto()) return 1;
  const std::string url = args.string("lcm-url", channels::kDefaultUrl);
  const std::string channel = args.string("channel-prefix") + channels::kArm;
  const std::string walk_channel = args.string("channel-prefix") + channels::kWalkCommand;
  lcm_t* lcm = openLcmBus(url.c_str());
  if (lcm == nullptr) return 1;
  std::vector<Bytes> captured, captured_walk;
  lcm_subscription_t* sub = lcm_subscribe(lcm, channel.c_str(), &onCapture, &captured);
  lcm_subscription_t* walk_sub = lcm_subscribe(lcm, walk_channel.c_str(), &onCapture, &captured_walk);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(capture_s);
  while (std::chrono::steady_clock::now() < until) lcm_handle_timeout(lcm, 20);
  lcm_unsubscribe(lcm, sub);
  lcm_unsubscribe(lcm, walk_sub);

  const OperatorKey own = generateOperatorKey(1), own99 = generateOperatorKey(99);
  const int n = static_cast<int>(count);
  int failures = 0, sent = 0;
  auto publishOn = [&](const std::string& on, const Bytes& b) {
    if (lcm_publish(lcm, on.c_str(), b.data(), static_cast<unsigned>(b.size())) != 0) ++failures;
    ++sent;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  };
  auto publish = [&](const Bytes& b) { publishOn(channel, b); };
  auto signWalk = [&](const OperatorKey& key, std::int64_t ts) {
    biped_lcm::walk_command_t m{};
    m.speed_mps = speed;
    Bytes b(256);
    const int len = signMessage(m, key, 7, ts, walk_channel.c_str(), b.data(), static_cast<int>(b.size()));
    b.resize(static_cast<std::size_t>(len));
    return b;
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
    publish(encode(m));                                     // zero_mac
    publish(sign(kDisarm, own, realtimeUs()));              // foreign_key
    publish(sign(kDisarm, own99, realtimeUs()));            // foreign_id
    publish(sign(kArm, own, realtimeUs() + 3600000000LL));  // future
  }
  for (const Bytes& c : captured_walk) publishOn(walk_channel, c);  // walk_replay
  for (const Bytes& c : captured_walk) {
    Bytes b = c;
    if (b.size() > kSpeedExponentOffset) b[kSpeedExponentOffset] ^= 0x01;  // walk_flip_speed
    publishOn(walk_channel, b);
  }
  for (int i = 0; i < n; ++i) {
    biped_lcm::walk_command_t m{};
    m.speed_mps = speed;
    Bytes b(static_cast<std::size_t>(m.getEncodedSize()));
    m.encode(b.data(), 0, static_cast<int>(b.size()));
    publishOn(walk_channel, b);                              // walk_unsigned
    publishOn(walk_channel, signWalk(own, realtimeUs()));    // walk_foreign_key
    publishOn(walk_channel, signWalk(own99, realtimeUs()));  // walk_foreign_id
  }
  const int k = static_cast<int>(captured.size()), kw = static_cast<int>(captured_walk.size());
  std::printf(
      "{\"sent\": %d, \"captured\": %d, \"captured_walk\": %d, \"expected\": {\"unknown_key\": %d, "
      "\"malformed\": %d, \"bad_signature\": %d, \"replay\": %d}}\n",
      sent, k, kw, 4 * n, n, 4 * n + 2 * k + kw, k + kw);
  lcm_destroy(lcm);
  return failures ? 1 : 0;
}
