// A foot contact switch that bounces: for bounce_s after every change of the true contact
// (touchdown and lift-off) each sample reads open or closed at random (p = 1/2); then it reads
// the truth.
#pragma once

#include <cstdint>
#include <random>

namespace biped::sim {

class ContactSwitch {
 public:
  ContactSwitch(double bounce_s, std::uint64_t seed) : bounce_s_(bounce_s), rng_(seed) {}
  bool read(bool contact, double time_s) {
    if (have_last_ && contact != last_) bounce_until_ = time_s + bounce_s_;
    have_last_ = true;
    last_ = contact;
    // A tolerance of 1e-9 s: a sample exactly bounce_s after the change already reads the truth.
    if (bounce_s_ > 0.0 && time_s < bounce_until_ - 1e-9) return (rng_() & 1u) != 0;
    return contact;
  }

 private:
  double bounce_s_;
  double bounce_until_ = -1.0;
  bool last_ = false, have_last_ = false;
  std::mt19937_64 rng_;
};

}  // namespace biped::sim
