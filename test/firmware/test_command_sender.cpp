// The command's hand-over to the sender thread (--command-send thread, transport/command_sender.h), the
// state subscription's queue and the lockstep loop's reception on the loop's thread (transport/lcm_io.h),
// on the real LCM udpm transport inside a private network namespace (tools/netns-run).
#include <gtest/gtest.h>
#include <lcm/lcm.h>
#include <time.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "biped_lcm/robot_state_t.hpp"
#include "channels.h"
#include "gait_library.h"
#include "support/allocation_counter.h"
#include "transport/command_sender.h"
#include "transport/lcm_io.h"

namespace biped {
namespace {

constexpr const char* kUrl = channels::kDefaultUrl;  // inside the test's private network namespace

biped_lcm::motor_command_t command(std::int64_t seq) {
  biped_lcm::motor_command_t c{};
  c.seq = seq;
  c.utime = seq * 1000;
  for (int j = 0; j < 6; ++j) c.torque[j] = 0.1 * static_cast<double>(j);
  return c;
}

constexpr std::int64_t kLateWakeNs = 200000;

void sleepUs(int us) { std::this_thread::sleep_for(std::chrono::microseconds(us)); }

TEST(CommandSender, SendsEveryCommandPostedAPeriodApartWithoutAllocating) {
  CommandSender sender;
  std::string error;
  ASSERT_TRUE(sender.start(kUrl, "TEST_CMDSEND_COMMAND", error)) << error;
  // Start-up: the sender's first send (LCM sets up its transmit lock then). Waited for, not slept
  // for: on a loaded machine the sender may not run for tens of ms.
  const std::int64_t first = monotonicNs();
  sender.post(command(1), first, first);  // on time: its deadline is its wake-up
  for (int i = 0; i < 2000 && sender.sent() < 1; ++i) sleepUs(1000);
  ASSERT_EQ(sender.sent(), 1);
  sleepUs(1000);
  // Only this thread and the sender thread run here (a publish-only LCM instance has no thread of
  // its own): the process-wide count covers the sender's publishing.
  const std::uint64_t before = test::allocationCount();
  std::uint64_t posting_thread = 0;
  {
    test::AllocationScope scope;
    for (int i = 2; i <= 300; ++i) {
      const std::int64_t wake = monotonicNs();
      sender.post(command(i), wake - kLateWakeNs, wake);  // a wake-up 200 us after its deadline
      sleepUs(1000);
    }
    posting_thread = scope.allocations();
  }
  const std::uint64_t process = test::allocationCount() - before;
  sender.stop();
  EXPECT_EQ(posting_thread, 0u);
  EXPECT_EQ(process, 0u);
  EXPECT_EQ(sender.posted(), 300);
  EXPECT_EQ(sender.failures(), 0);
  // A period apart, the sender keeps up (a stall of the machine may still make it skip one).
  EXPECT_EQ(sender.sent() + sender.superseded(), 300);
  EXPECT_GE(sender.sent(), 290);
  EXPECT_EQ(sender.latency().n, sender.sent());
  EXPECT_EQ(sender.latencyHistogram().total(), sender.sent());
  // The latency runs from the loop's wake-up (here: the post) to the end of the send.
  EXPECT_GE(sender.latency().min, sender.sendTime().min);
  EXPECT_GT(sender.sendTime().min, 0.0);
  // From the deadline: the wake-up's lateness on top, for every command but the first.
  EXPECT_EQ(sender.timing().from_deadline.n, sender.sent());
  EXPECT_GE(sender.timing().from_deadline.min, sender.latency().min);
  EXPECT_GE(sender.timing().from_deadline.max, sender.latency().max - 1e-9);
  EXPECT_GE(sender.timing().from_deadline.avg(), sender.latency().avg() + 0.9 * kLateWakeNs * 1e-3 * 298 / 300);
}

TEST(CommandSender, CountsTheCommandsANewerOneOverwrote) {
  CommandSender sender;
  std::string error;
  ASSERT_TRUE(sender.start(kUrl, "TEST_CMDSEND_COMMAND", error)) << error;
  for (int i = 1; i <= 2000; ++i) {
    const std::int64_t now = monotonicNs();
    sender.post(command(i), now, now);
  }               // far faster than a send
  sender.stop();  // sends the newest one still in the slot
  EXPECT_EQ(sender.posted(), 2000);
  EXPECT_EQ(sender.sent() + sender.failures() + sender.superseded(), 2000);
  EXPECT_GE(sender.sent(), 1);
}

TEST(CommandSender, StopsWithNothingPosted) {
  CommandSender sender;
  std::string error;
  ASSERT_TRUE(sender.start(kUrl, "TEST_CMDSEND_COMMAND", error)) << error;
  sender.stop();
  EXPECT_EQ(sender.sent(), 0);
  EXPECT_EQ(sender.superseded(), 0);
  EXPECT_EQ(sender.latency().n, 0);
}

struct Counter {
  std::atomic<int> handled{0};
  static void onMessage(const lcm_recv_buf_t*, const char*, void* self) { static_cast<Counter*>(self)->handled++; }
};

// Messages published while nobody calls lcm_handle (the receive thread starved by a stall of its
// CPU): LCM's reading thread queues them, up to the subscription's capacity, and drops the rest.
int handledAfterBacklog(int capacity, int messages) {
  lcm_t* rx = lcm_create(kUrl);
  lcm_t* tx = lcm_create(kUrl);
  if (rx == nullptr || tx == nullptr) return -1;
  Counter counter;
  if (subscribeQueued(rx, "TEST_QUEUE_STATE", &Counter::onMessage, &counter, capacity) == nullptr) return -1;
  std::vector<std::uint8_t> payload(300, 0);
  for (int i = 0; i < messages; ++i) {
    lcm_publish(tx, "TEST_QUEUE_STATE", payload.data(), static_cast<unsigned>(payload.size()));
    sleepUs(200);  // 5 kHz: LCM's thread keeps the socket drained, so only its queue can overflow
  }
  sleepUs(300000);
  while (lcm_handle_timeout(rx, 50) > 0) {
  }
  lcm_destroy(tx);
  lcm_destroy(rx);
  return counter.handled.load();
}

TEST(StateQueue, LcmsDefaultCapacityDropsABacklogBeyondThirtyOne) {
  // The cause of the soak's silent losses: 30 is LCM 1.3's default (it keeps one more).
  const int handled = handledAfterBacklog(30, 150);
  EXPECT_GE(handled, 30);
  EXPECT_LE(handled, 32);
}

TEST(StateQueue, TheFirmwaresCapacityKeepsAStallsBacklog) {
  // 150 states: a 150 ms stall at 1 kHz, beyond the SIL's 100 ms stale limit.
  EXPECT_EQ(handledAfterBacklog(LcmStateReceiver::kStateQueueCapacity, 150), 150);
}

// A state the validator accepts: controller 0's fixed point, left stance.
std::vector<std::uint8_t> validState(std::int64_t seq) {
  biped_lcm::robot_state_t s{};
  s.seq = seq;
  s.utime = 1000 * seq;
  const GaitParameters& g = gains::kGaits[0];
  const int joints[] = {kStanceHip, kStanceKnee, kSwingHip, kSwingKnee, kShoulder, kElbow};
  for (int j = 0; j < 6; ++j) s.joint_position[j] = g.fixed_point[joints[j]];
  s.has_joint_velocity = true;
  s.imu_pitch = g.fixed_point[kTorsoPitch];
  s.foot_contact[0] = true;
  std::vector<std::uint8_t> b(s.getEncodedSize());
  s.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

TEST(LockstepReceiver, HandlesStatesOnTheWaitingThreadAndTimesOutWithoutOne) {
  StateMailbox<ReceivedState> mailbox;
  InputValidator validator;
  LcmStateReceiver receiver{mailbox, validator};
  std::string error;
  ASSERT_TRUE(
      receiver.start(kUrl, "TEST_LOCKSTEP_STATE", "TEST_LOCKSTEP_ARM", LcmStateReceiver::ReceiveOn::kCaller, error))
      << error;
  EXPECT_FALSE(receiver.hasOwnThread());

  // Nothing on the bus: false, after the timeout and not long after it.
  const std::int64_t t0 = monotonicNs();
  EXPECT_FALSE(receiver.waitForArrival(30000000));
  const double waited_ms = static_cast<double>(monotonicNs() - t0) * 1e-6;
  std::printf("no state: waitForArrival(30 ms) returned after %.1f ms\n", waited_ms);
  EXPECT_GE(waited_ms, 29.0);
  EXPECT_LT(waited_ms, 1000.0);  // generous: a stalled machine, never a hang

  // A state published from elsewhere is handled inside the wait and reaches the mailbox.
  lcm_t* tx = lcm_create(kUrl);
  ASSERT_NE(tx, nullptr);
  const std::vector<std::uint8_t> state = validState(1);
  lcm_publish(tx, "TEST_LOCKSTEP_STATE", state.data(), static_cast<unsigned>(state.size()));
  EXPECT_TRUE(receiver.waitForArrival(2000000000));
  ReceivedState got;
  ASSERT_GT(mailbox.readIfNewer(0, got), 0u);
  EXPECT_EQ(got.seq, 1);
  EXPECT_EQ(validator.accepted(), 1);
  EXPECT_EQ(receiver.receiveErrors(), 0);

  // A message that is not a state wakes the wait but does not end it.
  const std::vector<std::uint8_t> garbage(40, 0xAB);
  lcm_publish(tx, "TEST_LOCKSTEP_STATE", garbage.data(), static_cast<unsigned>(garbage.size()));
  EXPECT_FALSE(receiver.waitForArrival(200000000));
  EXPECT_EQ(receiver.received(), 2);
  EXPECT_EQ(validator.accepted(), 1);
  lcm_destroy(tx);
  receiver.stop();
}

}  // namespace
}  // namespace biped
