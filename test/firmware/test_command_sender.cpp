// The command's hand-over to the sender thread (--command-send thread, app/command_sender.h) and
// the state subscription's queue (app/lcm_io.h), on the real LCM udpm transport inside a private
// network namespace (tools/netns-run).
#include <gtest/gtest.h>
#include <lcm/lcm.h>
#include <time.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "app/command_sender.h"
#include "app/lcm_io.h"
#include "support/allocation_counter.h"

namespace biped {
namespace {

constexpr const char* kUrl = "udpm://239.255.76.67:7667?ttl=0";

biped_lcm::motor_command_t command(std::int64_t seq) {
  biped_lcm::motor_command_t c{};
  c.seq = seq;
  c.utime = seq * 1000;
  for (int j = 0; j < 6; ++j) c.torque[j] = 0.1 * static_cast<double>(j);
  return c;
}

void sleepUs(int us) { std::this_thread::sleep_for(std::chrono::microseconds(us)); }

TEST(CommandSender, SendsEveryCommandPostedAPeriodApartWithoutAllocating) {
  CommandSender sender;
  std::string error;
  ASSERT_TRUE(sender.start(kUrl, "TEST_CMDSEND_COMMAND", error)) << error;
  // Start-up: the sender's first send (LCM sets up its transmit lock then). Waited for, not slept
  // for: on a loaded machine the sender may not run for tens of ms.
  sender.post(command(1), monotonicNs());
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
      sender.post(command(i), monotonicNs());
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
}

TEST(CommandSender, CountsTheCommandsANewerOneOverwrote) {
  CommandSender sender;
  std::string error;
  ASSERT_TRUE(sender.start(kUrl, "TEST_CMDSEND_COMMAND", error)) << error;
  for (int i = 1; i <= 2000; ++i) sender.post(command(i), monotonicNs());  // far faster than a send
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

}  // namespace
}  // namespace biped
