// A content hash of gait records (FNV-1a, 64 bit, over the bit patterns of every field), so the
// firmware can check at start-up that the compiled library is the one the generator wrote.
#pragma once

#include <cstdint>
#include <cstring>

#include "control/gait.h"

namespace biped {

inline std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

inline std::uint64_t hashDouble(std::uint64_t h, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return fnv1a(h, &bits, sizeof bits);
}

inline std::uint64_t gaitLibraryHash(const GaitParameters* gaits, int count) {
  std::uint64_t h = 14695981039346656037ull;
  for (int g = 0; g < count; ++g) {
    const GaitParameters& p = gaits[g];
    h = hashDouble(h, p.nominal_payload_kg);
    const std::int64_t degree = p.degree;
    h = fnv1a(h, &degree, sizeof degree);
    for (int i = 0; i < kNumActuated; ++i)
      for (int k = 0; k <= kMaxBezierDegree; ++k) h = hashDouble(h, p.alpha[i][k]);
    h = hashDouble(h, p.theta_plus);
    h = hashDouble(h, p.theta_minus);
    h = hashDouble(h, p.kp);
    h = hashDouble(h, p.kd);
    h = hashDouble(h, p.step_duration_s);
    for (double v : p.fixed_point) h = hashDouble(h, v);
  }
  return h;
}

}  // namespace biped
