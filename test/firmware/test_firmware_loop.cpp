// The firmware's hard timed loop with the real LCM transport (udpm, run inside a private network
// namespace by tools/netns-run): it keeps its rate, allocates nothing on the loop thread, and
// reports latency, execution time and missed deadlines. Thresholds are generous for a shared
// 2-core machine, but a loop that does not keep time fails.
#include <gtest/gtest.h>

#include <lcm/lcm.h>

#include <atomic>
#include <cstdio>
#include <thread>

#include "app/firmware_loop.h"
#include "app/stack_watermark.h"
#include "biped_lcm/robot_state_t.hpp"
#include "channels.h"
#include "gait_library.h"
#include "support/allocation_counter.h"

namespace biped {
namespace {

constexpr const char* kUrl = "udpm://239.255.76.67:7667?ttl=0";

// Publishes plausible states at ~1 kHz on the state channel until stopped.
void feedStates(const std::atomic<bool>& run, const std::string& channel) {
  lcm_t* lcm = lcm_create(kUrl);
  ASSERT_NE(lcm, nullptr);
  const GaitParameters& g = gains::kGaits[0];
  std::vector<std::uint8_t> buf(1024);
  for (std::int64_t seq = 1; run.load(); ++seq) {
    biped_lcm::robot_state_t s{};
    s.seq = seq;
    s.utime = seq * 1000;
    const int order[6] = {kStanceHip, kStanceKnee, kSwingHip, kSwingKnee, kShoulder, kElbow};
    for (int j = 0; j < 6; ++j) s.joint_position[j] = g.fixed_point[order[j]];
    s.has_joint_velocity = true;
    s.imu_pitch = g.fixed_point[kTorsoPitch];
    s.foot_contact[0] = true;
    const int n = s.encode(buf.data(), 0, static_cast<int>(buf.size()));
    lcm_publish(lcm, channel.c_str(), buf.data(), static_cast<unsigned>(n));
    std::this_thread::sleep_for(std::chrono::microseconds(1000));
  }
  lcm_destroy(lcm);
}

void runTimed(double rate_hz, double seconds, SupervisorMode mode) {
  LoopConfig cfg;
  cfg.lcm_url = kUrl;
  cfg.channel_prefix = "TEST_";
  cfg.rate_hz = rate_hz;
  cfg.duration_s = seconds;
  cfg.firmware.supervisor.mode = mode;
  cfg.firmware.stale_ms = 200;  // the feeder is a best-effort thread
  FirmwareLoop loop(gains::kGaits, gains::kGaitCount, gains::kLibraryHash, cfg);
  std::string error;
  ASSERT_TRUE(loop.start(error)) << error;
  std::atomic<bool> feeding{true}, keep{true};
  std::thread feeder(feedStates, std::cref(feeding), std::string("TEST_") + channels::kState);
  std::uint64_t allocations = 0;
  StackWatermark stack;
  {
    test::AllocationScope scope;  // counts the loop thread only
    stack.paint();
    loop.run(keep);
    allocations = scope.allocations();
  }
  feeding = false;
  feeder.join();
  loop.stop();
  const LoopTiming& t = loop.timing();
  const double expected = rate_hz * seconds;
  std::printf("%s at %.0f Hz for %.0f s: %lld ticks (expected %.0f), missed %lld, wake-up latency p50/p99/max %.0f/%.0f/%.1f us, "
              "exec p50/p99/max %.0f/%.0f/%.1f us, valid states %lld, loop-thread allocations %llu, loop stack %zu bytes\n",
              supervisorModeName(mode), rate_hz, seconds, static_cast<long long>(t.ticks()), expected,
              static_cast<long long>(t.missed()), t.latencyHistogram().percentile(50), t.latencyHistogram().percentile(99),
              t.latency().max, t.executionHistogram().percentile(50), t.executionHistogram().percentile(99), t.execution().max,
              static_cast<long long>(loop.validator().accepted()), static_cast<unsigned long long>(allocations), stack.highWaterBytes());
  EXPECT_EQ(allocations, 0u);
  // Counters add up (the receive thread may still add one state after the last tick).
  EXPECT_EQ(loop.statesReceived(), loop.validator().accepted() + [&] {
    std::int64_t d = 0;
    for (int r = 0; r < kNumDropReasons; ++r) d += loop.validator().drops(static_cast<DropReason>(r));
    return d;
  }());
  const std::int64_t unread = loop.validator().accepted() - loop.ticksWithNewState() - loop.statesSuperseded();
  EXPECT_GE(unread, 0);
  EXPECT_LE(unread, 1);
  // Bounded stack: measured ~7.5 KB; the budget is generous (sanitizers move frames around, so
  // only the plain build is held to it).
  EXPECT_GT(stack.highWaterBytes(), 0u);
#ifndef BIPED_SANITIZER_BUILD
  EXPECT_LT(stack.highWaterBytes(), 32u * 1024u);
#endif
  EXPECT_GE(static_cast<double>(t.ticks()), 0.97 * expected);
  EXPECT_LE(static_cast<double>(t.ticks()), 1.01 * expected + 1);
  EXPECT_LE(static_cast<double>(t.missed()), 0.05 * expected);  // generous: shared machine, no RT priority
  EXPECT_GT(loop.validator().accepted(), static_cast<std::int64_t>(0.5 * seconds * 1000));
  EXPECT_EQ(loop.core().mode(), FirmwareMode::kWalking);
  EXPECT_EQ(loop.publishFailures(), 0);
}

TEST(FirmwareLoop, KeepsItsRateWithoutAllocating) { runTimed(1000, 4, SupervisorMode::kBracket); }
TEST(FirmwareLoop, KeepsItsRateWithTheDenseBank) { runTimed(1000, 3, SupervisorMode::kBank401); }
TEST(FirmwareLoop, KeepsTwoKilohertz) { runTimed(2000, 3, SupervisorMode::kBracket); }

}  // namespace
}  // namespace biped
