// The firmware's hard timed loop with the real LCM transport (udpm, run inside a private network
// namespace by tools/netns-run), walking: a state stream recorded from a closed-loop ODE walk at
// 250 g is replayed at 1 kHz, so step transitions, controller switches and estimator bank resets
// happen on the loop thread while its allocations, deadlines and overruns are counted.
//
// The machine is judged in the same run: a cyclictest-like sleeper thread beside the loop counts
// the periods the machine itself lost. The loop fails on what is its own doing (allocations,
// execution past the deadline beyond what the machine explains, counters that do not add up, a
// walk that did not happen), never on absolute latencies: those are in docs/timing.md.
#include <gtest/gtest.h>
#include <lcm/lcm.h>
#include <sys/resource.h>
#include <time.h>

#include <atomic>
#include <cstdio>
#include <thread>
#include <vector>

#include "app/firmware_loop.h"
#include "biped_lcm/robot_state_t.hpp"
#include "channels.h"
#include "gait_library.h"
#include "ode/ode_plant.h"
#include "platform/stack_watermark.h"
#include "support/allocation_counter.h"

namespace biped {
namespace {

constexpr const char* kUrl = channels::kDefaultUrl;  // inside the test's private network namespace
constexpr double kPayloadKg = 0.25;

// A closed-loop walk on the ODE plant with the same controller and supervisor, one state per ms.
const std::vector<SensedState>& recordedWalk(double seconds) {
  static std::vector<SensedState> states;
  if (static_cast<double>(states.size()) >= seconds * 1000) return states;
  states.clear();
  sim::OdePlant plant(sim::OdePlantOptions{}, [](int, double) { return kPayloadKg; });
  const GaitParameters& g = gains::kGaits[0];
  plant.reset(Eigen::Map<const Vec7<double>>(g.fixed_point), Eigen::Map<const Vec7<double>>(g.fixed_point + 7),
              kLeftLeg);
  WalkingController c(gains::kGaits, gains::kGaitCount, SupervisorConfig{}, 0);
  for (int i = 0; i < seconds * 1000 && !plant.failure().failed; ++i) {
    SensedState s = plant.sense();
    s.time_s = static_cast<double>(std::llround(s.time_s * 1e6) + 1) * 1e-6;
    states.push_back(s);
    plant.advanceHeld(c.tick(s).command, 1e-3);
  }
  return states;
}

// Replays the recording on the state channel at 1 kHz, on absolute deadlines, until stop_at_ns.
void replay(const std::atomic<bool>& run, const std::string& channel, const std::vector<SensedState>& states,
            std::atomic<std::int64_t>& published, std::int64_t stop_at_ns) {
  lcm_t* lcm = lcm_create(kUrl);
  ASSERT_NE(lcm, nullptr);
  std::vector<std::uint8_t> buf(1024);
  timespec next;
  clock_gettime(CLOCK_MONOTONIC, &next);
  for (std::size_t i = 0; i < states.size() && run.load() && monotonicNs() < stop_at_ns; ++i) {
    const SensedState& s = states[i];
    biped_lcm::robot_state_t m{};
    m.seq = static_cast<std::int64_t>(i) + 1;
    m.utime = std::llround(s.time_s * 1e6);
    m.has_joint_velocity = true;
    for (int j = 0; j < 6; ++j) {
      m.joint_position[j] = s.joint_position[j];
      m.joint_velocity[j] = s.joint_velocity[j];
    }
    m.imu_pitch = s.torso_pitch;
    m.gyro_pitch_rate = s.torso_pitch_rate;
    m.foot_contact[0] = s.foot_contact[0];
    m.foot_contact[1] = s.foot_contact[1];
    const int n = m.encode(buf.data(), 0, static_cast<int>(buf.size()));
    lcm_publish(lcm, channel.c_str(), buf.data(), static_cast<unsigned>(n));
    ++published;
    next.tv_nsec += 1000000;
    if (next.tv_nsec >= 1000000000) {
      next.tv_nsec -= 1000000000;
      ++next.tv_sec;
    }
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
  }
  lcm_destroy(lcm);
}

// cyclictest beside the loop: sleeps to absolute 1 ms deadlines at the same (default) priority
// and counts the periods the machine lost (a wake-up later than a period).
struct Sleeper {
  std::atomic<bool> run{true};
  std::int64_t wakeups = 0, lost_periods = 0;
  double max_latency_us = 0;
  std::thread thread{[this] {
    std::int64_t deadline = monotonicNs() + 1000000;
    while (run.load()) {
      const timespec ts{static_cast<time_t>(deadline / 1000000000LL), static_cast<long>(deadline % 1000000000LL)};
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
      const std::int64_t late = monotonicNs() - deadline;
      ++wakeups;
      max_latency_us = std::max(max_latency_us, static_cast<double>(late) * 1e-3);
      if (late > 1000000) lost_periods += late / 1000000;
      deadline += 1000000 * (1 + (late > 0 ? late / 1000000 : 0));
    }
  }};
  void stop() {
    run = false;
    thread.join();
  }
};

void runTimed(double rate_hz, double seconds, SupervisorMode mode, CommandSend send = CommandSend::kLoop,
              double wake_early_us = 0.0) {
  const std::vector<SensedState>& walk = recordedWalk(seconds + 1.0);
  ASSERT_GE(walk.size(), static_cast<std::size_t>(seconds * 1000));
  LoopConfig cfg;
  cfg.lcm_url = kUrl;
  cfg.channel_prefix = "TEST_";
  cfg.rate_hz = rate_hz;
  cfg.duration_s = seconds;
  cfg.firmware.supervisor.mode = mode;
  cfg.firmware.stale_ms = 200;  // the replay is a best-effort thread
  cfg.firmware.arm_at_start = true;
  cfg.command_send = send;
  cfg.wake_early_us = wake_early_us;
  FirmwareLoop loop(gains::kGaits, gains::kGaitCount, gains::kLibraryHash, cfg);
  std::string error;
  ASSERT_TRUE(loop.start(error)) << error;
  std::atomic<bool> feeding{true}, keep{true};
  std::atomic<std::int64_t> published{0};
  // The feeder stops 100 ms before the loop (half the stale limit): by the last tick every state
  // it sent has been received and read or superseded, whatever the machine's scheduling did to the
  // few milliseconds around the loop's end.
  const std::int64_t feed_until = monotonicNs() + static_cast<std::int64_t>((seconds - 0.1) * 1e9);
  std::thread feeder(replay, std::cref(feeding), std::string("TEST_") + channels::kState, std::cref(walk),
                     std::ref(published), feed_until);
  Sleeper sleeper;
  std::uint64_t allocations = 0;
  StackWatermark stack;
  rusage usage_before{}, usage_after{};
  {
    test::AllocationScope scope;  // counts the loop thread only
    stack.paint();
    getrusage(RUSAGE_THREAD, &usage_before);  // loop.run() runs on this thread
    loop.run(keep);
    getrusage(RUSAGE_THREAD, &usage_after);
    allocations = scope.allocations();
  }
  sleeper.stop();
  feeding = false;
  feeder.join();
  loop.stop();
  const LoopTiming& t = loop.timing();
  const double expected = rate_hz * seconds;
  const double period_us = 1e6 / rate_hz;
  const std::int64_t steps = loop.core().walking().stepsCompleted();
  std::printf(
      "%s at %.0f Hz for %.0f s: %lld ticks + %lld missed periods (expected %.0f), overruns %lld, wake-up latency "
      "p50/p99/max %.0f/%.0f/%.1f us, exec p50/p99/max %.0f/%.0f/%.1f us; sleeper beside it: %lld wake-ups, "
      "%lld periods lost, max latency %.1f us; walk: %lld steps, %lld decisions, valid states %lld, superseded %lld; "
      "loop-thread allocations %llu, loop stack %zu bytes\n",
      supervisorModeName(mode), rate_hz, seconds, static_cast<long long>(t.ticks()), static_cast<long long>(t.missed()),
      expected, static_cast<long long>(t.overruns()), t.latencyHistogram().percentile(50),
      t.latencyHistogram().percentile(99), t.latency().max, t.executionHistogram().percentile(50),
      t.executionHistogram().percentile(99), t.execution().max, static_cast<long long>(sleeper.wakeups),
      static_cast<long long>(sleeper.lost_periods), sleeper.max_latency_us, static_cast<long long>(steps),
      static_cast<long long>(loop.decisionsPosted()), static_cast<long long>(loop.validator().accepted()),
      static_cast<long long>(loop.statesSuperseded()), static_cast<unsigned long long>(allocations),
      stack.highWaterBytes());
  EXPECT_EQ(allocations, 0u);
  // Counters add up. The feeder stopped 100 ms before the last tick: every state accepted was read
  // by a tick or superseded (at most one still in flight on a machine that stalled the receive).
  EXPECT_EQ(loop.statesReceived(), loop.validator().accepted() + loop.validator().totalDrops());
  const std::int64_t unread = loop.validator().accepted() - loop.ticksWithNewState() - loop.statesSuperseded();
  EXPECT_GE(unread, 0);
  EXPECT_LE(unread, 1);
  // Every period is either a tick or a missed deadline: missed deadlines are counted per period.
  // Within 2, and the periods a stall of the machine took at the run's ends (the sleeper's lost
  // milliseconds, in this rate's periods): the end is checked between ticks.
  const double end_slack = 2 + static_cast<double>(sleeper.lost_periods) * rate_hz / 1000.0;
  EXPECT_GE(static_cast<double>(t.ticks() + t.missed()), expected - end_slack);
  EXPECT_LE(static_cast<double>(t.ticks() + t.missed()), expected + end_slack);
  // Our own execution past the deadline: rare, and not more than the machine explains. (A sleeper
  // that lost periods saw a machine that can also stretch our execution.)
  // The kernel also says how often it took the CPU away from the loop thread (involuntary context
  // switches: other runnable work on a saturated machine, not our execution).
  const long preempted = usage_after.ru_nivcsw - usage_before.ru_nivcsw;
  std::printf("loop thread preempted %ld times (involuntary context switches)\n", preempted);
  EXPECT_LE(static_cast<double>(t.overruns()),
            0.01 * expected + 3 + static_cast<double>(sleeper.lost_periods) + static_cast<double>(preempted));
  EXPECT_LT(t.executionHistogram().percentile(50), period_us);
  // Bounded stack: measured ~7.5 KB; the budget is generous (sanitizers move frames around, so
  // only the plain build is held to it).
  EXPECT_GT(stack.highWaterBytes(), 0u);
#ifndef BIPED_SANITIZER_BUILD
  EXPECT_LT(stack.highWaterBytes(), 32u * 1024u);
#endif
  // It walked: steps and their decisions on the loop thread, no trip, still walking.
  EXPECT_GE(steps, static_cast<std::int64_t>(seconds / 0.56) - 2);
  EXPECT_GE(loop.decisionsPosted(), steps);
  EXPECT_EQ(loop.decisionsDropped(), 0);
  EXPECT_EQ(loop.core().safeModeEntries(), 0) << tripName(loop.core().lastTrip());
  EXPECT_EQ(loop.core().mode(), FirmwareMode::kWalking);
  EXPECT_GT(loop.validator().accepted(), static_cast<std::int64_t>(0.5 * seconds * 1000));
  EXPECT_EQ(loop.publishFailures(), 0);
  EXPECT_GT(loop.telemetry().published(), static_cast<std::int64_t>(seconds * 10) - 2);
  // Every tick's command was sent, or (sender thread only) overwritten by the next one; the
  // command latency is counted for each one sent.
  std::printf("command send %s: %lld sent, %lld superseded, latency p50/p99/max %.0f/%.0f/%.1f us\n",
              commandSendName(send), static_cast<long long>(loop.commandsSent()),
              static_cast<long long>(loop.commandsSuperseded()), loop.commandLatencyHistogram().percentile(50),
              loop.commandLatencyHistogram().percentile(99), loop.commandLatency().max);
  EXPECT_EQ(loop.commandsSent() + loop.commandsSuperseded(), t.ticks());
  EXPECT_EQ(loop.commandLatency().n, loop.commandsSent());
  if (send == CommandSend::kLoop) {
    EXPECT_EQ(loop.commandsSuperseded(), 0);
  }
  EXPECT_LE(static_cast<double>(loop.commandsSuperseded()),
            0.01 * expected + static_cast<double>(sleeper.lost_periods));
  // Waking early, the spin ends at the deadline: no tick ever starts before it.
  if (wake_early_us > 0) {
    EXPECT_GE(t.latency().min, 0.0);
  }
}

TEST(FirmwareLoop, WalksAtOneKilohertzWithoutAllocating) { runTimed(1000, 4, SupervisorMode::kBracket); }
TEST(FirmwareLoop, WalksWithTheDenseBank) { runTimed(1000, 3, SupervisorMode::kBank401); }
TEST(FirmwareLoop, WalksAtTwoKilohertz) { runTimed(2000, 3, SupervisorMode::kBracket); }
TEST(FirmwareLoop, WalksWithTheCommandSenderThread) {
  runTimed(1000, 3, SupervisorMode::kBracket, CommandSend::kThread);
}
TEST(FirmwareLoop, WalksWakingEarlyAndSpinningToTheDeadline) {
  runTimed(1000, 3, SupervisorMode::kBracket, CommandSend::kThread, 50.0);
}

}  // namespace
}  // namespace biped
