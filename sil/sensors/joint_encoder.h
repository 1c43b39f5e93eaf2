// An absolute joint encoder: the angle rounded to the nearest count of 2 pi / 2^bits.
#pragma once

#include <cmath>

namespace biped::sim {

class JointEncoder {
 public:
  explicit JointEncoder(int bits) : count_(bits > 0 ? 2.0 * M_PI / std::ldexp(1.0, bits) : 0.0) {}
  double read(double angle) const { return count_ > 0.0 ? count_ * std::round(angle / count_) : angle; }
  double count() const { return count_; }  // rad, 0 when exact

 private:
  double count_;
};

}  // namespace biped::sim
