// Cost of signed messages (docs/safety.md, "Signed messages"): signing and checking an operator
// command (arm_command_t: encode + HMAC-SHA-512-256; decode + HMAC + constant-time compare +
// window + sender table) and a robot_state_t of the 1 kHz state stream (the same, without the
// sender table), next to the state's bare encode and decode. Keys prepared as the firmware does.
// Run: build/bin/bench-control --benchmark_filter='Sign|Verify|State'
#include <benchmark/benchmark.h>

#include <array>

#include "transport/message_auth.h"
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
  const PreparedKey key = prepareKey(benchKey());
  biped_lcm::arm_command_t m{};
  m.action = biped_lcm::arm_command_t::ACTION_ARM;
  std::array<std::uint8_t, 256> buf{};
  std::int64_t ts = realtimeUs();
  for (auto _ : state) {
    ++m.seq;
    benchmark::DoNotOptimize(signMessage(m, key, 1, ++ts, kArmChannel, buf.data(), static_cast<int>(buf.size())));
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
  MessageVerifier v;
  v.configure(ring, AuthWindow{});
  biped_lcm::arm_command_t m{};
  std::array<std::uint8_t, 256> buf{};
  const std::int64_t now = realtimeUs();
  const int n = signMessage(m, ring.keys[0], 1, now, kArmChannel, buf.data(), static_cast<int>(buf.size()));
  for (auto _ : state) {
    biped_lcm::arm_command_t out;
    benchmark::DoNotOptimize(v.verify(buf.data(), static_cast<std::uint32_t>(n), kArmChannel, now, out));
  }
  if (v.count(AuthOutcome::kAccepted) != 1) state.SkipWithError("the first check must accept");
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

// Signing a state as the plant does (sil-plant --key-file): envelope, encode, MAC.
void BM_SignState(benchmark::State& state) {
  const PreparedKey key = prepareKey(benchKey());
  biped_lcm::robot_state_t s = aState();
  std::array<std::uint8_t, 512> buf{};
  std::int64_t ts = realtimeUs();
  for (auto _ : state) {
    ++s.seq;
    benchmark::DoNotOptimize(signMessage(s, key, 1000, ++ts, kStateChannel, buf.data(), static_cast<int>(buf.size())));
  }
}
BENCHMARK(BM_SignState);

// Checking one as the firmware's receiver does with a key: decode, MAC, compare, window.
void BM_VerifyState(benchmark::State& state) {
  OperatorKeyRing ring;
  ring.keys[0] = benchKey();
  ring.count = 1;
  MessageVerifier v;
  v.configure(ring, AuthWindow{}, MessageVerifier::Replay::kNone);
  biped_lcm::robot_state_t s = aState();
  std::array<std::uint8_t, 512> buf{};
  const std::int64_t now = realtimeUs();
  const int n = signMessage(s, ring.keys[0], 1000, now, kStateChannel, buf.data(), static_cast<int>(buf.size()));
  for (auto _ : state) {
    biped_lcm::robot_state_t out;
    benchmark::DoNotOptimize(v.verify(buf.data(), static_cast<std::uint32_t>(n), kStateChannel, now, out));
  }
  if (v.rejected() != 0) state.SkipWithError("every check must accept");
}
BENCHMARK(BM_VerifyState);

}  // namespace
}  // namespace biped
