// Coulomb friction for one toe contact as an explicit force bound: ODE's boxed friction rows
// take a bound in newtons (dContactApprox0), and the bound that makes |f_t| <= mu f_n exact depends
// on f_n, which the same solve produces. This finds it by re-solving: a step is accepted when its
// contact force obeys Coulomb's law for the bound used (inside the cone, and not held below it).
// When the toe slides, f_n is (locally) affine in the bound, b = mu f_n(b) is solved by secant
// steps, typically within two re-solves.
#pragma once

#include <limits>

namespace biped::sim::ode {

class CoulombBound {
 public:
  // Starts a step with a first guess (mu f_n of the previous step, or infinity: sticking).
  void start(double bound_N) {
    bound_ = bound_N;
    samples_ = 0;
  }
  double bound() const { return bound_; }

  // The solve with bound() gave (f_t, f_n). True if it obeys Coulomb's law within `tolerance`
  // (relative); otherwise sets the bound for the next solve.
  bool accept(double f_t, double f_n, double mu, double tolerance);

 private:
  double bound_ = std::numeric_limits<double>::infinity();
  int samples_ = 0;  // saturated solves seen in this step: (bound, f_n)
  double sample_bound_[2] = {};
  double sample_fn_[2] = {};
};

}  // namespace biped::sim::ode
