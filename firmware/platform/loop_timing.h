// Loop statistics as cyclictest reports them: wake-up latency (actual wake minus deadline) and
// execution time, min/avg/max and 1 us histograms (to 2 ms), plus missed deadlines (per skipped
// period) and overruns. Fixed size; int64 counters last 29 million years at 10 kHz.
#pragma once

#include <array>
#include <cstdint>

namespace biped {

class Histogram {
 public:
  static constexpr int kBuckets = 2000;  // 1 us each; the last collects everything above
  void add(double us) {
    const int b = us < 0 ? 0 : (us >= kBuckets - 1 ? kBuckets - 1 : static_cast<int>(us));
    ++counts_[b];
    ++total_;
  }
  // Upper edge (us) of the bucket holding the pct-th percentile.
  double percentile(double pct) const;
  std::int64_t count(int bucket) const { return counts_[bucket]; }
  std::int64_t total() const { return total_; }

 private:
  std::array<std::int64_t, kBuckets> counts_{};
  std::int64_t total_ = 0;
};

class LoopTiming {
 public:
  struct Stat {
    double min = 0, max = 0, sum = 0;
    std::int64_t n = 0;
    void add(double v) {
      if (n == 0 || v < min) min = v;
      if (n == 0 || v > max) max = v;
      sum += v;
      ++n;
    }
    double avg() const { return n ? sum / static_cast<double>(n) : 0.0; }
  };

  void addWakeup(double latency_us) {
    latency_.add(latency_us);
    latency_hist_.add(latency_us);
  }
  void addExecution(double us) {
    exec_.add(us);
    exec_hist_.add(us);
  }
  void addMissed(std::int64_t periods = 1) { missed_ += periods; }
  void addOverrun() { ++overruns_; }
  void addTick() { ++ticks_; }

  const Stat& latency() const { return latency_; }
  const Stat& execution() const { return exec_; }
  const Histogram& latencyHistogram() const { return latency_hist_; }
  const Histogram& executionHistogram() const { return exec_hist_; }
  std::int64_t missed() const { return missed_; }
  std::int64_t overruns() const { return overruns_; }
  std::int64_t ticks() const { return ticks_; }

 private:
  Stat latency_, exec_;
  Histogram latency_hist_, exec_hist_;
  std::int64_t missed_ = 0;  // periods skipped
  std::int64_t overruns_ = 0;  // ticks whose execution ran past the next deadline
  std::int64_t ticks_ = 0;
};

}  // namespace biped
