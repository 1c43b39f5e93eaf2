// LCM transport of the firmware. Reception has its own LCM instance and, for the timed loop, its
// own thread: decode, validate, hand the state to the loop through the mailbox and wake it;
// a lockstep loop, which has nothing to do until a state arrives, receives on the loop's thread
// instead (one hand-over fewer a tick: LCM's reading thread wakes the loop directly);
// arm/disarm requests and speed commands are verified (common/message_auth.h: signed with the operator's key, newer
// than the sender's last, within the clock window) and only then counted into atomics the loop reads; every rejection
// is counted by reason. A failing lcm_handle_timeout is counted and backed off (10 ms), never retried hot. Publishing
// uses a second instance owned by the loop, encoding into a fixed buffer (no heap).
#pragma once

#include <lcm/lcm.h>
#include <semaphore.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include "commander/input_validator.h"
#include "estimation/finite_difference_velocity.h"
#include "platform/state_mailbox.h"
#include "transport/message_auth.h"

namespace biped {

std::int64_t monotonicNs();

// lcm_subscribe, then the subscription's queue capacity: how many messages LCM's own reading
// thread keeps for lcm_handle before it drops the rest (uncounted). nullptr on failure.
lcm_subscription_t* subscribeQueued(lcm_t* lcm, const char* channel, lcm_msg_handler_t handler, void* user,
                                    int capacity);

class LcmStateReceiver {
 public:
  // States LCM may hold for this thread (lcm_subscription_set_queue_capacity). LCM 1.3's default
  // is 30: its own socket-reading thread drops any state beyond 30 waiting for lcm_handle, without
  // counting it anywhere. A stall of the loop's CPU longer than ~31 ms at 1 kHz (the shared VM
  // stalls for up to 100 ms) then lost states silently: a soak lost 67 after a 97.9 ms stall. 1000
  // states (1 s at 1 kHz, 10x the SIL's stale limit; ~0.4 kB each) fit LCM's ring (200 kB, grown by half when full).
  static constexpr int kStateQueueCapacity = 1000;

  LcmStateReceiver(StateMailbox<ReceivedState>& mailbox, InputValidator& validator)
      : mailbox_(mailbox), validator_(validator) {
    sem_init(&arrivals_, 0, 0);
  }
  ~LcmStateReceiver() {
    stop();
    sem_destroy(&arrivals_);
  }
  enum class ReceiveOn { kOwnThread, kCaller };
  // False (with a message) if LCM cannot be set up on this URL. kCaller: no thread of its own;
  // messages are handled inside waitForArrival, on the thread that calls it.
  bool start(const std::string& url, const std::string& state_channel, const std::string& arm_channel, ReceiveOn on,
             std::string& error);
  // With kCaller, from the thread that calls waitForArrival (it destroys the LCM instance).
  void stop();
  // Lockstep: waits up to timeout_ns (CLOCK_MONOTONIC) for a state to arrive (true if one did).
  bool waitForArrival(std::int64_t timeout_ns);
  bool hasOwnThread() const { return thread_.joinable(); }
  // Handles one raw message (also the fuzzing entry point).
  void handle(const void* data, std::uint32_t size, std::int64_t received_ns);
  // The keys, the timestamp window and the channels' names (the MAC covers them); before
  // start(), or before the first message when there is no bus. Without keys every operator
  // command is rejected (kUnknownKey) and states are taken unsigned, as before signing; with
  // keys, states must be signed with one of them.
  void configureAuth(const OperatorKeyRing& keys, const AuthWindow& window, const std::string& arm_channel,
                     const std::string& state_channel) {
    commands_.configure(keys, window, MessageVerifier::Replay::kPerSender);
    states_.configure(keys, window, MessageVerifier::Replay::kNone);
    arm_channel_ = arm_channel;
    state_channel_ = state_channel;
  }
  // Handles one raw arm_command_t received at now_us (CLOCK_REALTIME): acted on (counted in
  // armRequests() or disarmRequests()) only if commands().verify accepts it.
  void handleArm(const void* data, std::uint32_t size, std::int64_t now_us);
  void handleArm(const void* data, std::uint32_t size) { handleArm(data, size, realtimeUs()); }
  std::int64_t armRequests() const { return arm_requests_.load(std::memory_order_acquire); }
  std::int64_t disarmRequests() const { return disarm_requests_.load(std::memory_order_acquire); }
  // Speed commands (walk_command_t on walk_channel, before start()): authentic ones inside
  // [lo, hi] m/s are taken; outside it, or with no range (a firmware walking one speed: lo = hi = 0),
  // they are counted as kBadAction. Received whether or not speeds are taken, so every one is counted.
  void configureSpeedCommands(const std::string& walk_channel, double lo_mps, double hi_mps) {
    walk_channel_ = walk_channel;
    speed_lo_mps_ = lo_mps;
    speed_hi_mps_ = hi_mps;
  }
  void handleWalk(const void* data, std::uint32_t size, std::int64_t now_us);
  void handleWalk(const void* data, std::uint32_t size) { handleWalk(data, size, realtimeUs()); }
  // Accepted speed commands so far, and the newest one's speed (read the count first).
  std::int64_t speedCommands() const { return speed_commands_.load(std::memory_order_acquire); }
  double commandedSpeed() const { return speed_mps_.load(std::memory_order_acquire); }
  // Every operator command by outcome (accepted, or why it was rejected).
  const MessageVerifier& commands() const { return commands_; }
  // Every state by its signature's outcome (all zero without keys: states are then not checked).
  const MessageVerifier& stateAuth() const { return states_; }
  bool statesSigned() const { return states_.keyCount() > 0; }
  std::int64_t receiveErrors() const { return receive_errors_.load(std::memory_order_relaxed); }
  int consecutiveReceiveErrors() const { return consecutive_errors_.load(std::memory_order_relaxed); }
  // Messages handled so far, valid or not: received = validator accepted + drops.
  std::int64_t received() const { return received_.load(std::memory_order_relaxed); }
  // The receive thread (valid after start()), for its scheduling.
  std::thread::native_handle_type threadHandle() { return thread_.native_handle(); }

 private:
  static void onMessage(const lcm_recv_buf_t* rbuf, const char* channel, void* self);
  static void onArm(const lcm_recv_buf_t* rbuf, const char* channel, void* self);
  static void onWalk(const lcm_recv_buf_t* rbuf, const char* channel, void* self);
  enum class Handled { kOk, kInterrupted, kFailed };
  // One lcm_handle_timeout; a failure is counted, an interrupted wait is not.
  Handled handleOnce(int timeout_ms);

  StateMailbox<ReceivedState>& mailbox_;
  InputValidator& validator_;
  FiniteDifferenceVelocity velocity_;      // receive thread only
  std::atomic<std::int64_t> received_{0};  // every message on the state channel
  lcm_t* lcm_ = nullptr;
  std::thread thread_;
  std::atomic<bool> running_{false};
  MessageVerifier commands_, states_;  // the thread that receives (their counts are atomic)
  std::string arm_channel_, state_channel_, walk_channel_;
  double speed_lo_mps_ = 0.0, speed_hi_mps_ = 0.0;
  std::atomic<std::int64_t> arm_requests_{0}, disarm_requests_{0}, receive_errors_{0}, speed_commands_{0};
  std::atomic<double> speed_mps_{0.0};
  std::atomic<int> consecutive_errors_{0};
  sem_t arrivals_;
};

class LcmPublisher {
 public:
  ~LcmPublisher();
  bool open(const std::string& url, std::string& error);
  // Encodes msg into the fixed buffer and publishes it; false on failure (counted by the caller).
  template <typename Message>
  bool publish(const char* channel, const Message& msg) {
    const int size = msg.encode(buffer_.data(), 0, static_cast<int>(buffer_.size()));
    if (size < 0 || lcm_ == nullptr) return false;
    return lcm_publish(lcm_, channel, buffer_.data(), static_cast<unsigned int>(size)) == 0;
  }

 private:
  lcm_t* lcm_ = nullptr;
  std::array<std::uint8_t, 16384> buffer_{};
};

}  // namespace biped
