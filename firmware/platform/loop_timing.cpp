#include "platform/loop_timing.h"

namespace biped {

double Histogram::percentile(double pct) const {
  if (total_ == 0) return 0.0;
  const double target = pct / 100.0 * static_cast<double>(total_);
  std::int64_t seen = 0;
  for (int b = 0; b < kBuckets; ++b) {
    seen += counts_[b];
    if (static_cast<double>(seen) >= target) return b + 1.0;
  }
  return kBuckets;
}

}  // namespace biped
