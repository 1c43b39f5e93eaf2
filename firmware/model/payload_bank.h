// Accelerations for many candidate payloads at one state and input, sharing one factorization.
//
// M(p) = M0 + p Jh^T Jh. With x = M0^-1 (B u - h0 - p h1) (two shared solves),
// Woodbury gives qdd(p) = x - p W (I + p S)^-1 (Jh x), W = M0^-1 Jh^T (7x2), S = Jh W (2x2).
// Per candidate: one 2x2 solve and a few 7-vector operations.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "model/dynamics.h"

namespace biped {

class PayloadBankSolver {
 public:
  // Factorizes M0 and prepares the shared terms for this state and input.
  void prepare(const DynamicsTerms<double>& d, const Vec6<double>& u) {
    llt_.compute(d.M0);
    const Vec7<double> rhs0 = inputForce<double>(u) - d.h0;
    a0_ = llt_.solve(rhs0);
    a1_ = llt_.solve(d.h1);
    W_ = llt_.solve(d.hand_jacobian.transpose());
    S_ = d.hand_jacobian * W_;
    z0_ = d.hand_jacobian * a0_;
    z1_ = d.hand_jacobian * a1_;
  }

  bool ok() const { return llt_.info() == Eigen::Success; }
  // M0^-1 rhs with the factorization prepare() made (for others that need the same solve).
  template <typename Rhs>
  auto solveM0(const Eigen::MatrixBase<Rhs>& rhs) const {
    return llt_.solve(rhs);
  }

  Vec7<double> accelerations(double p) const {
    const Vec7<double> x = a0_ - p * a1_;
    const Vec2<double> jx = z0_ - p * z1_;
    const Mat2<double> core = Mat2<double>::Identity() + p * S_;
    return x - p * (W_ * core.inverse() * jx);
  }

  // Fills out[i] for every candidate; count must not exceed the output's capacity.
  template <typename OutIt>
  void accelerations(const double* payloads, int count, OutIt out) const {
    for (int i = 0; i < count; ++i) out[i] = accelerations(payloads[i]);
  }

 private:
  Eigen::LLT<Mat7<double>> llt_;
  Vec7<double> a0_, a1_;
  Mat72<double> W_;
  Mat2<double> S_;
  Vec2<double> z0_, z1_;
};

}  // namespace biped
