// The monitoring level a settled search sees when the payload has not changed: under sensor noise
// and model errors the best candidate's l_p(T_h) is not ~0 but the window's noise level. Kept as
// the median of the last few settled windows' winners, so one disturbed step (a push, a rough
// touchdown) moves it little and has left it again a few steps later. Fixed memory.
#pragma once

#include <algorithm>
#include <array>
#include <utility>

namespace biped {

class SettledLevel {
 public:
  static constexpr int kWindows = 5;

  void reset() {
    count_ = 0;
    next_ = 0;
  }
  void add(double level) {
    levels_[next_] = level;
    next_ = (next_ + 1) % kWindows;
    count_ = std::min(count_ + 1, kWindows);
  }
  int count() const { return count_; }
  // Median of the kept windows (the lower middle one for an even count); 0 when empty.
  double median() const {
    if (count_ == 0) return 0.0;
    // Insertion sort of at most kWindows values (std::sort trips GCC 12's -Warray-bounds here).
    std::array<double, kWindows> sorted = levels_;
    for (int i = 1; i < count_; ++i)
      for (int j = i; j > 0 && sorted[j] < sorted[j - 1]; --j) std::swap(sorted[j], sorted[j - 1]);
    return sorted[(count_ - 1) / 2];
  }

 private:
  std::array<double, kWindows> levels_{};
  int count_ = 0, next_ = 0;
};

}  // namespace biped
