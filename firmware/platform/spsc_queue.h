// A fixed-capacity single-producer single-consumer ring without locks: the loop pushes (never
// waits; a full ring drops the item and says so), the telemetry thread pops.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

namespace biped {

template <typename T, std::size_t N>
class SpscQueue {
  static_assert(N >= 2 && (N & (N - 1)) == 0, "capacity: a power of two");

 public:
  bool push(const T& v) {
    const std::uint64_t h = head_.load(std::memory_order_relaxed);
    if (h - tail_.load(std::memory_order_acquire) >= N) return false;
    items_[h % N] = v;
    head_.store(h + 1, std::memory_order_release);
    return true;
  }
  bool pop(T& out) {
    const std::uint64_t t = tail_.load(std::memory_order_relaxed);
    if (t == head_.load(std::memory_order_acquire)) return false;
    out = items_[t % N];
    tail_.store(t + 1, std::memory_order_release);
    return true;
  }

 private:
  std::array<T, N> items_{};
  alignas(64) std::atomic<std::uint64_t> head_{0};  // 64-bit: no wrap in any lifetime
  alignas(64) std::atomic<std::uint64_t> tail_{0};
};

}  // namespace biped
