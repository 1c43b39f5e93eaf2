#include "transport/lcm_io.h"

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <chrono>

#include "biped_lcm/arm_command_t.hpp"
#include "biped_lcm/robot_state_t.hpp"
#include "biped_lcm/walk_command_t.hpp"
#include "transport/lcm_bus.h"

namespace biped {

std::int64_t monotonicNs() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

lcm_subscription_t* subscribeQueued(lcm_t* lcm, const char* channel, lcm_msg_handler_t handler, void* user,
                                    int capacity) {
  lcm_subscription_t* sub = lcm_subscribe(lcm, channel, handler, user);
  if (sub != nullptr && lcm_subscription_set_queue_capacity(sub, capacity) != 0) {
    lcm_unsubscribe(lcm, sub);
    return nullptr;
  }
  return sub;
}

bool LcmStateReceiver::start(const std::string& url, const std::string& state_channel, const std::string& arm_channel,
                             ReceiveOn on, std::string& error) {
  lcm_ = openLcmBus(url.c_str());
  if (lcm_ == nullptr) {
    error = "cannot open LCM at '" + url + "' (for udpm, a multicast route is needed: see README)";
    return false;
  }
  if (subscribeQueued(lcm_, state_channel.c_str(), &LcmStateReceiver::onMessage, this, kStateQueueCapacity) ==
      nullptr) {
    error = "cannot subscribe to " + state_channel;
    lcm_destroy(lcm_);
    lcm_ = nullptr;
    return false;
  }
  arm_channel_ = arm_channel;
  state_channel_ = state_channel;
  if (lcm_subscribe(lcm_, arm_channel.c_str(), &LcmStateReceiver::onArm, this) == nullptr) {
    error = "cannot subscribe to " + arm_channel;
    lcm_destroy(lcm_);
    lcm_ = nullptr;
    return false;
  }
  if (!walk_channel_.empty() &&
      lcm_subscribe(lcm_, walk_channel_.c_str(), &LcmStateReceiver::onWalk, this) == nullptr) {
    error = "cannot subscribe to " + walk_channel_;
    lcm_destroy(lcm_);
    lcm_ = nullptr;
    return false;
  }
  running_ = true;
  if (on == ReceiveOn::kCaller) {
    // udpm makes its socket and reading thread at the first handle (tcpq connects at create);
    // make them now, at start-up, where the thread placement (setupLibraryThreads) finds the thread.
    if (lcm_get_fileno(lcm_) < 0) {
      error = "cannot receive on LCM at '" + url + "'";
      stop();
      return false;
    }
    return true;
  }
  thread_ = std::thread([this] {
    while (running_.load(std::memory_order_relaxed)) {
      if (handleOnce(50) == Handled::kFailed)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));  // never spin on a broken socket
    }
  });
  return true;
}

LcmStateReceiver::Handled LcmStateReceiver::handleOnce(int timeout_ms) {
  errno = 0;
  if (lcm_handle_timeout(lcm_, timeout_ms) >= 0) {
    consecutive_errors_.store(0, std::memory_order_relaxed);
    return Handled::kOk;
  }
  if (errno == EINTR) return Handled::kInterrupted;  // a signal (SIGINT to stop), not a broken socket
  receive_errors_.fetch_add(1, std::memory_order_relaxed);
  consecutive_errors_.fetch_add(1, std::memory_order_relaxed);
  return Handled::kFailed;
}

void LcmStateReceiver::stop() {
  if (!running_.exchange(false)) return;
  if (thread_.joinable()) thread_.join();
  lcm_destroy(lcm_);
  lcm_ = nullptr;
}

void LcmStateReceiver::onMessage(const lcm_recv_buf_t* rbuf, const char*, void* self) {
  static_cast<LcmStateReceiver*>(self)->handle(rbuf->data, rbuf->data_size, monotonicNs());
}

void LcmStateReceiver::onArm(const lcm_recv_buf_t* rbuf, const char*, void* self) {
  static_cast<LcmStateReceiver*>(self)->handleArm(rbuf->data, rbuf->data_size);
}

void LcmStateReceiver::handleArm(const void* data, std::uint32_t size, std::int64_t now_us) {
  biped_lcm::arm_command_t msg{};
  if (commands_.verify(data, size, arm_channel_.c_str(), now_us, msg) != AuthOutcome::kAccepted) return;
  if (msg.action == biped_lcm::arm_command_t::ACTION_ARM) {
    arm_requests_.fetch_add(1, std::memory_order_release);
  } else if (msg.action == biped_lcm::arm_command_t::ACTION_DISARM) {
    disarm_requests_.fetch_add(1, std::memory_order_release);
  } else {
    commands_.reclassify(AuthOutcome::kAccepted, AuthOutcome::kBadAction);
  }
}

void LcmStateReceiver::onWalk(const lcm_recv_buf_t* rbuf, const char*, void* self) {
  static_cast<LcmStateReceiver*>(self)->handleWalk(rbuf->data, rbuf->data_size);
}

void LcmStateReceiver::handleWalk(const void* data, std::uint32_t size, std::int64_t now_us) {
  biped_lcm::walk_command_t msg{};
  if (commands_.verify(data, size, walk_channel_.c_str(), now_us, msg) != AuthOutcome::kAccepted) return;
  // Authentic, but a speed this firmware cannot walk (NaN fails both comparisons).
  if (!(msg.speed_mps >= speed_lo_mps_ && msg.speed_mps <= speed_hi_mps_) || speed_hi_mps_ <= 0.0) {
    commands_.reclassify(AuthOutcome::kAccepted, AuthOutcome::kBadAction);
    return;
  }
  speed_mps_.store(msg.speed_mps, std::memory_order_relaxed);
  speed_commands_.fetch_add(1, std::memory_order_release);
}

void LcmStateReceiver::handle(const void* data, std::uint32_t size, std::int64_t received_ns) {
  received_.fetch_add(1, std::memory_order_relaxed);
  biped_lcm::robot_state_t msg{};
  const int used = msg.decode(data, 0, static_cast<int>(size));
  if (used < 0) {
    validator_.countDrop(DropReason::kDecode);
    return;
  }
  if (static_cast<std::uint32_t>(used) != size) {
    validator_.countDrop(DropReason::kWrongSize);
    return;
  }
  if (statesSigned()) {
    const AuthOutcome a = states_.checkDecoded(data, size, state_channel_.c_str(), realtimeUs(), msg);
    states_.record(a);
    if (a != AuthOutcome::kAccepted) {
      validator_.countDrop(DropReason::kUnauthenticated);
      return;
    }
  }
  ReceivedState r;
  r.seq = msg.seq;
  r.utime = msg.utime;
  r.received_ns = received_ns;
  r.state.time_s = static_cast<double>(msg.utime) * 1e-6;
  for (int j = 0; j < kNumPhysicalJoints; ++j) {
    r.state.joint_position[j] = msg.joint_position[j];
    r.state.joint_velocity[j] = msg.joint_velocity[j];
  }
  r.state.has_joint_velocity = msg.has_joint_velocity;
  r.state.torso_pitch = msg.imu_pitch;  // today's firmware trusts the IMU's own pitch and the gyro
  r.state.torso_pitch_rate = msg.gyro_pitch_rate;
  r.state.accel[0] = msg.accel[0];
  r.state.accel[1] = msg.accel[1];
  r.state.foot_contact[0] = msg.foot_contact[0];
  r.state.foot_contact[1] = msg.foot_contact[1];
  r.state.has_motor_position = msg.has_motor_position;
  for (int j = 0; j < kNumPhysicalJoints; ++j) r.state.motor_position[j] = msg.motor_position[j];
  // Encoders only: velocities by finite differences against the last accepted state, validated
  // with the rest (an encoder jump gives an implausible rate and is dropped).
  if (!r.state.has_joint_velocity) velocity_.differentiate(r.state.joint_position, r.utime, r.state.joint_velocity);
  if (!validator_.accept(r)) return;
  velocity_.commit(r.state.joint_position, r.utime);
  mailbox_.write(r);
  // One pending wake-up is enough (the mailbox holds only the newest state); posting every state
  // would, in the timed loop that never waits, overflow SEM_VALUE_MAX after 25 days at 1 kHz.
  int pending = 0;
  if (sem_getvalue(&arrivals_, &pending) == 0 && pending == 0) sem_post(&arrivals_);
}

bool LcmStateReceiver::waitForArrival(std::int64_t timeout_ns) {
  // sem_clockwait on CLOCK_MONOTONIC: a wall-clock step (NTP, settimeofday) cannot stretch or
  // cut the wait as it could with sem_timedwait's CLOCK_REALTIME.
  const std::int64_t until = monotonicNs() + timeout_ns;
  if (!thread_.joinable()) {
    // Received here: handle what LCM delivers until a valid state has posted, or time is up.
    while (sem_trywait(&arrivals_) != 0) {
      const std::int64_t left_ns = until - monotonicNs();
      if (left_ns <= 0 || !running_.load(std::memory_order_relaxed)) return false;
      const int left_ms = static_cast<int>(std::min<std::int64_t>((left_ns + 999999) / 1000000, 1000));
      const Handled h = handleOnce(left_ms);
      if (h == Handled::kInterrupted) return false;  // let the loop see why (it may be told to stop)
      if (h == Handled::kFailed) {
        const timespec pause{0, 10000000};  // a broken socket: back off, never spin
        nanosleep(&pause, nullptr);
      }
    }
    return true;
  }
  const timespec deadline{static_cast<time_t>(until / 1000000000LL), static_cast<long>(until % 1000000000LL)};
  if (sem_clockwait(&arrivals_, CLOCK_MONOTONIC, &deadline) != 0) return false;  // timeout or a signal
  while (sem_trywait(&arrivals_) == 0) {
  }  // coalesce: the mailbox holds only the newest state
  return true;
}

LcmPublisher::~LcmPublisher() {
  if (lcm_) lcm_destroy(lcm_);
}

bool LcmPublisher::open(const std::string& url, std::string& error) {
  lcm_ = openLcmBus(url.c_str());
  if (lcm_ == nullptr) error = "cannot open LCM at '" + url + "' for publishing";
  return lcm_ != nullptr;
}

}  // namespace biped
