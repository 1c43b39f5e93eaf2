// Reproducible random states of the robot for model tests.
#pragma once

#include <random>

#include "model/coordinates.h"

namespace biped::test {

struct RandomState {
  Vec7<double> q;
  Vec7<double> qd;
};

class StateSampler {
 public:
  explicit StateSampler(unsigned seed) : rng_(seed) {}

  RandomState next() {
    std::uniform_real_distribution<double> angle(-1.2, 1.2), rate(-3.0, 3.0);
    RandomState s;
    for (int i = 0; i < kNumCoords; ++i) {
      s.q[i] = angle(rng_);
      s.qd[i] = rate(rng_);
    }
    return s;
  }

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

 private:
  std::mt19937 rng_;
};

}  // namespace biped::test
