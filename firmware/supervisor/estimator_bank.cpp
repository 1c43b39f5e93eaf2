#include "supervisor/estimator_bank.h"

#include <cmath>

namespace biped {

void EstimatorBank::reset(const double* candidates_kg, int count, double model_offset_kg, double model_gain) {
  count_ = count < 0 ? 0 : (count > kMaxCandidates ? kMaxCandidates : count);
  const bool identity = model_offset_kg == 0.0 && model_gain == 1.0;
  for (int i = 0; i < count_; ++i) {
    candidates_[i] = candidates_kg[i];
    model_kg_[i] = identity ? candidates_kg[i] : model_offset_kg + model_gain * candidates_kg[i];
    monitoring_[i] = 0.0;
    error_[i].setZero();
  }
  have_previous_ = false;
  filter_settled_ = false;
  fit_on_ = fit_requested_;
  fit_.reset(count_);
}

void EstimatorBank::finishWindow() {
  if (!fit_on_) return;
  fit_.finish();
  for (int i = 0; i < count_; ++i) monitoring_[i] = fit_.corrected(i, monitoring_[i]);
}

void EstimatorBank::clearErrors() {
  for (int i = 0; i < count_; ++i) error_[i].setZero();
  fit_.clearFiltered();
}

void EstimatorBank::setMeasurementFilter(const LowPass2Coefficients* c) {
  filter_on_ = c != nullptr;
  if (c) filter_ = *c;
  filter_settled_ = false;
}

void EstimatorBank::update(const DynamicsTerms<double>& terms, const Vec7<double>& qd, const Vec6<double>& u, double dt,
                           double lambda, bool in_window) {
  if (have_previous_ && dt > 0.0) {
    // qdd_p at this state under the input held during the tick that just ended.
    solver_.prepare(terms, previous_u_);
    solver_ok_ = solver_.ok();
    if (solver_ok_) {
      solver_.accelerations(model_kg_.data(), count_, qdd_scratch_.begin());
      const double decay = std::exp(-lambda * dt);
      const double gain = lambda > 0.0 ? (1.0 - decay) / lambda : dt;
      const Vec7<double> measured = (qd - previous_qd_) / dt;
      if (fit_on_) {
        Eigen::Matrix<double, 7, kNumActuated> unit = Eigen::Matrix<double, 7, kNumActuated>::Zero();
        unit.topRows<kNumActuated>().setIdentity();
        fit_.update(solver_.solveM0(unit), qd, previous_u_, decay, gain, filter_on_ ? &filter_ : nullptr, in_window,
                    dt);
      }
      for (int i = 0; i < count_; ++i) {
        Vec7<double> predicted = 0.5 * (qdd_start_[i] + qdd_scratch_[i]);
        if (filter_on_) {
          if (!filter_settled_) filtered_[i].settle(predicted);
          predicted = filtered_[i].step(filter_, predicted);
        }
        error_[i] = decay * error_[i] + gain * (predicted - measured);
        if (in_window) {
          monitoring_[i] += error_[i].squaredNorm() * dt;
          if (fit_on_) fit_.accumulate(i, error_[i], dt);
        }
      }
      filter_settled_ = true;
    }
  }
  solver_.prepare(terms, u);
  solver_ok_ = solver_.ok();
  if (solver_ok_) solver_.accelerations(model_kg_.data(), count_, qdd_start_.begin());
  previous_qd_ = qd;
  previous_u_ = u;
  have_previous_ = solver_ok_;
}

namespace {
bool better(double m_a, double c_a, double m_b, double c_b) { return m_a < m_b || (m_a == m_b && c_a < c_b); }
}  // namespace

int EstimatorBank::argmin() const {
  int best = 0;
  for (int i = 1; i < count_; ++i)
    if (better(monitoring_[i], candidates_[i], monitoring_[best], candidates_[best])) best = i;
  return best;
}

int EstimatorBank::second() const {
  if (count_ < 2) return -1;
  const int first = argmin();
  int best = -1;
  for (int i = 0; i < count_; ++i) {
    if (i == first) continue;
    if (best < 0 || better(monitoring_[i], candidates_[i], monitoring_[best], candidates_[best])) best = i;
  }
  return best;
}

}  // namespace biped
