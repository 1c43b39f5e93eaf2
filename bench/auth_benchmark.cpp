// Cost of signed messages (docs/safety.md, "Signed operator commands"): signing and checking an
// operator command (arm_command_t: encode + HMAC-SHA-512-256, decode + HMAC + constant-time
// compare + window), and what the same would cost per robot_state_t if the 1 kHz state stream
// were signed, next to its bare encode and decode. Run: build/bin/bench-control --benchmark_filter=Sign\|Verify\|State
#include <benchmark/benchmark.h>

#include <array>

#include "app/command_auth.h"
#include "biped_lcm/arm_command_t.hpp"
#include "biped_lcm/robot_state_t.hpp"

namespace biped {
namespace {

constexpr const char* kArmChannel = "ARM";
constexpr const char* kStateChannel = "STATE";

OperatorKey benchKey() {
  initCrypto();
  return generateOperatorKey(1);
}

void BM_SignArmCommand(benchmark::State& state) {
  const OperatorKey key = benchKey();
  biped_lcm::arm_command_t m{};
  m.action = biped_lcm::arm_command_t::ACTION_ARM;
  std::array<std::uint8_t, 256> buf{};
  std::int64_t ts = realtimeUs();
  for (auto _ : state) {
    ++m.seq;
    benchmark::DoNotOptimize(signCommand(m, key, 1, ++ts, kArmChannel, buf.data(), static_cast<int>(buf.size())));
  }
}
BENCHMARK(BM_SignArmCommand);

// The whole check of a genuine command: decode, key lookup, MAC, compare, window, sender table.
// The same bytes every iteration: from the second on it is a replay, rejected only after its MAC
// was checked, so each iteration costs what an accepted command costs.
void BM_VerifyArmCommand(benchmark::State& state) {
  OperatorKeyRing ring;
  ring.keys[0] = benchKey();
  ring.count = 1;
  CommandVerifier v;
  v.configure(ring, CommandWindow{});
  biped_lcm::arm_command_t m{};
  std::array<std::uint8_t, 256> buf{};
  const std::int64_t now = realtimeUs();
  const int n = signCommand(m, ring.keys[0], 1, now, kArmChannel, buf.data(), static_cast<int>(buf.size()));
  for (auto _ : state) {
    biped_lcm::arm_command_t out;
    benchmark::DoNotOptimize(v.verify(buf.data(), static_cast<std::uint32_t>(n), kArmChannel, now, out));
  }
  if (v.count(CommandAuth::kAccepted) != 1) state.SkipWithError("the first check must accept");
}
BENCHMARK(BM_VerifyArmCommand);

biped_lcm::robot_state_t aState() {
  biped_lcm::robot_state_t s{};
  s.seq = 1;
  for (int j = 0; j < 6; ++j) s.joint_position[j] = 0.1 * j;
  s.has_joint_velocity = true;
  return s;
}

void BM_EncodeState(benchmark::State& state) {
  biped_lcm::robot_state_t s = aState();
  std::array<std::uint8_t, 512> buf{};
  for (auto _ : state) {
    ++s.seq;
    benchmark::DoNotOptimize(s.encode(buf.data(), 0, static_cast<int>(buf.size())));
  }
}
BENCHMARK(BM_EncodeState);

void BM_DecodeState(benchmark::State& state) {
  const biped_lcm::robot_state_t s = aState();
  std::array<std::uint8_t, 512> buf{};
  const int n = s.encode(buf.data(), 0, static_cast<int>(buf.size()));
  for (auto _ : state) {
    biped_lcm::robot_state_t out;
    benchmark::DoNotOptimize(out.decode(buf.data(), 0, n));
  }
}
BENCHMARK(BM_DecodeState);

// Signing a state as the plant would: its encoding (163 bytes) plus a MAC over it.
void BM_SignState(benchmark::State& state) {
  const OperatorKey key = benchKey();
  biped_lcm::robot_state_t s = aState();
  std::array<std::uint8_t, 512> buf{};
  for (auto _ : state) {
    ++s.seq;
    const int n = s.encode(buf.data(), 0, static_cast<int>(buf.size()));
    commandMac(key, kStateChannel, buf.data(), static_cast<std::size_t>(n), buf.data() + n);
    benchmark::DoNotOptimize(buf[static_cast<std::size_t>(n)]);
  }
}
BENCHMARK(BM_SignState);

// Checking one as the firmware's receive thread would: the MAC and a constant-time compare, then
// the decode it does today.
void BM_VerifyState(benchmark::State& state) {
  const OperatorKey key = benchKey();
  const biped_lcm::robot_state_t s = aState();
  std::array<std::uint8_t, 512> buf{};
  const int n = s.encode(buf.data(), 0, static_cast<int>(buf.size()));
  commandMac(key, kStateChannel, buf.data(), static_cast<std::size_t>(n), buf.data() + n);
  for (auto _ : state) {
    std::uint8_t mac[kMacBytes];
    commandMac(key, kStateChannel, buf.data(), static_cast<std::size_t>(n), mac);
    const bool ok = std::memcmp(mac, buf.data() + n, kMacBytes) == 0;
    biped_lcm::robot_state_t out;
    benchmark::DoNotOptimize(ok ? out.decode(buf.data(), 0, n) : -1);
  }
}
BENCHMARK(BM_VerifyState);

}  // namespace
}  // namespace biped
