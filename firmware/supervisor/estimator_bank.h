// The multi-estimator (paper eq. 10) for up to kMaxCandidates payloads, with the monitoring
// signals (eq. 11). x_hat_p' = -lambda (x_hat_p - x) + f_p(x) + g_p(x) u. The position part of
// the error e_p = x_hat_p - x stays exactly zero, so only the velocity part is carried; it obeys
// e_p' = -lambda e_p + (qdd_p(x, u) - qdd). Over one tick (u held) it is integrated exactly for a
// linear-in-time drive, using qdd_p at both ends of the tick (trapezoid, O(dt^2) error) and the
// measured velocity change for qdd. Static memory; all candidates share the model terms and M0's
// factorization (PayloadBankSolver, 2x2 Woodbury corrections).
#pragma once

#include <array>

#include "common/second_order_lowpass.h"
#include "model/payload_bank.h"
#include "supervisor/actuator_fit.h"
#include "supervisor/candidates.h"

namespace biped {

class EstimatorBank {
 public:
  // Starts a new window: these candidates, every error and monitoring signal at zero. The model
  // predicts each candidate p with the payload model_offset_kg + model_gain x p: what the estimate
  // reads when p is carried on a robot with that estimate bias and gain (its robot file; 0 and 1:
  // the candidate itself, bit for bit).
  void reset(const double* candidates_kg, int count, double model_offset_kg = 0.0, double model_gain = 1.0);

  // One tick at the measured state (terms computed there), with u the input applied from now
  // until the next tick. Accumulates the monitoring signals while `in_window`.
  void update(const DynamicsTerms<double>& terms, const Vec7<double>& qd, const Vec6<double>& u, double dt,
              double lambda, bool in_window);

  // With filtered velocities (the firmware's estimate) the measured acceleration is the true one
  // through the velocity filter's low-pass: the predictions pass through the same low-pass, so
  // both sides of the residual are delayed alike. nullptr: off (exact velocities).
  void setMeasurementFilter(const LowPass2Coefficients* c);

  // Unknown friction fitted per candidate over the window (actuator_fit.h); takes effect at the
  // next reset.
  void setActuatorFit(bool on) { fit_requested_ = on; }
  bool frictionFit() const { return fit_on_; }
  // The window's end: with the friction fit on, each monitoring signal becomes the one left
  // after that candidate's best friction correction.
  void finishWindow();
  const ActuatorFit& friction() const { return fit_; }

  // Zeroes every estimator's error, keeping the filters (the end of the settling after impact).
  void clearErrors();

  int count() const { return count_; }
  double candidate(int i) const { return candidates_[i]; }
  double modelPayload(int i) const { return model_kg_[i]; }
  double monitoring(int i) const { return monitoring_[i]; }
  double errorNorm(int i) const { return error_[i].norm(); }
  // Index of the smallest monitoring signal; ties go to the lighter candidate (deterministic).
  int argmin() const;
  // Index of the second smallest (same tie rule); -1 with fewer than two candidates.
  int second() const;
  bool solverOk() const { return solver_ok_; }

 private:
  int count_ = 0;
  bool have_previous_ = false;
  bool solver_ok_ = true;
  Vec7<double> previous_qd_ = Vec7<double>::Zero();
  Vec6<double> previous_u_ = Vec6<double>::Zero();
  std::array<double, kMaxCandidates> candidates_{};
  std::array<double, kMaxCandidates> model_kg_{};  // the payload the model predicts each candidate with
  std::array<double, kMaxCandidates> monitoring_{};
  std::array<Vec7<double>, kMaxCandidates> error_{};
  std::array<Vec7<double>, kMaxCandidates> qdd_start_{};  // qdd_p at the start of the current tick
  std::array<Vec7<double>, kMaxCandidates> qdd_scratch_{};
  bool filter_on_ = false, filter_settled_ = false;
  LowPass2Coefficients filter_;
  std::array<LowPass2State<Vec7<double>>, kMaxCandidates> filtered_{};
  bool fit_requested_ = false, fit_on_ = false;
  ActuatorFit fit_;
  PayloadBankSolver solver_;
};

}  // namespace biped
