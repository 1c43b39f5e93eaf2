// --command-send thread: the motor command leaves the loop thread through a single-slot lock-free
// mailbox, and a sender thread at the loop's own SCHED_FIFO priority (on its CPU) publishes it.
// The loop's tick then ends when the command is in the slot and the sender is woken; the UDP
// multicast send (docs/timing.md: most of a tick with the send in the loop) runs after the tick,
// before the loop's next wake-up (equal FIFO priority: the sender does not preempt the tick).
//
// Nothing is hidden: every command carries the loop's wake-up time, and the sender records the
// command latency from that wake-up to the end of its send (the figure that matters to the
// plant), the send's own duration, and the commands it never sent because a newer one overwrote
// the slot first (superseded). Loop side: never blocks, never allocates. Sender side: its first
// send allocates once, inside LCM: the udpm transmit lock (a GStaticMutex) creates its GMutex on
// first use through g_slice, whose per-thread cache this new thread does not have yet (2 KB,
// seen in gdb); every later send allocates nothing
// (CommandSender.SendsEveryCommandPostedAPeriodApartWithoutAllocating).
#pragma once

#include <semaphore.h>

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include "biped_lcm/motor_command_t.hpp"
#include "platform/loop_timing.h"
#include "platform/state_mailbox.h"
#include "transport/lcm_io.h"

namespace biped {

// The command's timing, whichever thread sends it: from the loop's wake-up to the end of the send
// (latency), from the tick's deadline to the end of the send (what the plant waits for: the
// wake-up's own latency included; the timed loop's only, lockstep has no deadline), and the send
// itself (encode and lcm_publish).
struct CommandTiming {
  LoopTiming::Stat latency, from_deadline, send;
  Histogram latency_hist, from_deadline_hist, send_hist;
  void add(std::int64_t deadline_ns, std::int64_t wake_ns, std::int64_t send_start_ns, std::int64_t send_end_ns) {
    const double latency_us = static_cast<double>(send_end_ns - wake_ns) * 1e-3;
    const double from_deadline_us = static_cast<double>(send_end_ns - deadline_ns) * 1e-3;
    const double send_us = static_cast<double>(send_end_ns - send_start_ns) * 1e-3;
    latency.add(latency_us);
    latency_hist.add(latency_us);
    from_deadline.add(from_deadline_us);
    from_deadline_hist.add(from_deadline_us);
    send.add(send_us);
    send_hist.add(send_us);
  }
};

struct PendingCommand {
  biped_lcm::motor_command_t message;
  std::int64_t deadline_ns = 0;  // the deadline of the tick that computed it (its wake-up in lockstep)
  std::int64_t wake_ns = 0;      // the loop's wake-up for that tick
};

class CommandSender {
 public:
  CommandSender() { sem_init(&wake_, 0, 0); }
  ~CommandSender() {
    stop();
    sem_destroy(&wake_);
  }
  bool start(const std::string& url, const std::string& channel, std::string& error);
  // Sends what is still in the slot, then ends the thread. The statistics are final after it.
  void stop();

  // Loop side: the slot's seqlock write (release), then one wake-up. The semaphore counts at
  // most one pending wake-up: the slot holds only the newest command anyway.
  void post(const biped_lcm::motor_command_t& message, std::int64_t deadline_ns, std::int64_t wake_ns) {
    slot_.write(PendingCommand{message, deadline_ns, wake_ns});
    posted_.fetch_add(1, std::memory_order_relaxed);
    int waiting = 0;
    if (sem_getvalue(&wake_, &waiting) == 0 && waiting == 0) sem_post(&wake_);
  }

  std::thread::native_handle_type threadHandle() { return thread_.native_handle(); }
  std::int64_t posted() const { return posted_.load(std::memory_order_relaxed); }
  std::int64_t sent() const { return sent_.load(std::memory_order_relaxed); }
  std::int64_t failures() const { return failures_.load(std::memory_order_relaxed); }
  std::int64_t superseded() const { return superseded_.load(std::memory_order_relaxed); }
  // Sender thread only; read them after stop().
  const CommandTiming& timing() const { return timing_; }
  const LoopTiming::Stat& latency() const { return timing_.latency; }
  const Histogram& latencyHistogram() const { return timing_.latency_hist; }
  const LoopTiming::Stat& sendTime() const { return timing_.send; }

 private:
  void sendNewest();

  StateMailbox<PendingCommand> slot_;
  PendingCommand copy_{};      // sender thread only
  std::uint64_t version_ = 0;  // sender thread only
  sem_t wake_;
  LcmPublisher publisher_;  // sender thread only after start()
  std::string channel_;
  CommandTiming timing_;  // sender thread only
  std::atomic<bool> running_{false};
  std::atomic<std::int64_t> posted_{0}, sent_{0}, failures_{0}, superseded_{0};
  std::thread thread_;
};

}  // namespace biped
