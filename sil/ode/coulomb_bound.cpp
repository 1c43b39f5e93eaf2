#include "ode/coulomb_bound.h"

#include <algorithm>
#include <cmath>

namespace biped::sim::ode {

bool CoulombBound::accept(double f_t, double f_n, double mu, double tolerance) {
  const double limit = mu * std::max(f_n, 0.0);
  const double abs_t = std::abs(f_t);
  const bool saturated = std::isfinite(bound_) && abs_t >= bound_ * (1.0 - 1e-9);
  const bool outside = abs_t > limit * (1.0 + tolerance) + 1e-9;
  const bool held_below = saturated && bound_ < limit * (1.0 - tolerance) - 1e-9;
  if (!outside && !held_below) return true;

  double next = limit;
  if (saturated) {
    // Keep the last two saturated solves; with two, solve b = mu (f_n1 + k (b - b1)) for b.
    if (samples_ == 2) {
      sample_bound_[0] = sample_bound_[1];
      sample_fn_[0] = sample_fn_[1];
      samples_ = 1;
    }
    sample_bound_[samples_] = bound_;
    sample_fn_[samples_] = f_n;
    ++samples_;
    if (samples_ == 2 && sample_bound_[1] != sample_bound_[0]) {
      const double k = (sample_fn_[1] - sample_fn_[0]) / (sample_bound_[1] - sample_bound_[0]);
      const double denominator = 1.0 - mu * k;
      if (denominator > 1e-6) {
        const double b = mu * (sample_fn_[1] - k * sample_bound_[1]) / denominator;
        if (b > 0.0 && std::isfinite(b)) next = b;
      }
    }
  }
  bound_ = next;
  return false;
}

}  // namespace biped::sim::ode
