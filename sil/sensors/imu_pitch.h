// The IMU's own pitch output (what its built-in filter gives): true pitch plus a fixed mounting
// offset plus white noise of a given RMS per sample.
#pragma once

#include <cstdint>
#include <random>

namespace biped::sim {

class ImuPitch {
 public:
  // offset: the mounting offset (rad), drawn by the caller.
  ImuPitch(double noise_rms, double offset, std::uint64_t seed) : noise_(noise_rms), offset_(offset), rng_(seed) {}
  double read(double pitch) { return pitch + offset_ + (noise_ > 0.0 ? noise_ * normal_(rng_) : 0.0); }
  double offset() const { return offset_; }

 private:
  double noise_, offset_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace biped::sim
