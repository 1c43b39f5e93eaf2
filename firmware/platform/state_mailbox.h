// Hands the newest valid state from the LCM receive thread to the control loop without a lock:
// a sequence lock over relaxed atomic words. The writer never waits; the reader retries a torn
// read a bounded number of times and otherwise keeps what it had (it never blocks either).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace biped {

template <typename T> class StateMailbox {
  static_assert(std::is_trivially_copyable_v<T>, "the mailbox copies raw words");
  static constexpr std::size_t kWords = (sizeof(T) + 7) / 8;

 public:
  void write(const T& value) {
    std::uint64_t words[kWords] = {};
    std::memcpy(words, &value, sizeof(T));
    const std::uint64_t s = sequence_.load(std::memory_order_relaxed);
    sequence_.store(s + 1, std::memory_order_relaxed);  // odd: writing
    std::atomic_thread_fence(std::memory_order_release);
    for (std::size_t i = 0; i < kWords; ++i) data_[i].store(words[i], std::memory_order_relaxed);
    sequence_.store(s + 2, std::memory_order_release);
  }

  // Copies the newest value into out if there is one newer than `last_version`; returns its
  // version (even, > 0), or 0 when there is nothing new or every attempt was torn.
  std::uint64_t readIfNewer(std::uint64_t last_version, T& out) const {
    for (int attempt = 0; attempt < 8; ++attempt) {
      const std::uint64_t s1 = sequence_.load(std::memory_order_acquire);
      if (s1 == last_version || s1 == 0) return 0;
      if (s1 & 1u) continue;
      std::uint64_t words[kWords];
      for (std::size_t i = 0; i < kWords; ++i) words[i] = data_[i].load(std::memory_order_relaxed);
      std::atomic_thread_fence(std::memory_order_acquire);
      if (sequence_.load(std::memory_order_relaxed) != s1) continue;
      std::memcpy(&out, words, sizeof(T));
      return s1;
    }
    return 0;
  }

 private:
  std::atomic<std::uint64_t> sequence_{0};
  std::array<std::atomic<std::uint64_t>, kWords> data_{};
};

}  // namespace biped
