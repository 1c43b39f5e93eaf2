// Latency from sampling to publication in whole ticks (0 or 1): push this tick's sample, get the
// one to publish. Before the first full delay the oldest sample available is repeated.
#pragma once

namespace biped::sim {

template <typename T>
class SampleDelay {
 public:
  explicit SampleDelay(int ticks) : ticks_(ticks > 0 ? 1 : 0) {}
  T push(const T& sample) {
    if (ticks_ == 0) return sample;
    const T out = have_ ? held_ : sample;
    held_ = sample;
    have_ = true;
    return out;
  }

 private:
  int ticks_;
  T held_{};
  bool have_ = false;
};

}  // namespace biped::sim
