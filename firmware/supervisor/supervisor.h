// The high-level supervisor (paper Sec. II-B, IV-B, V): runs the multi-estimator over this step's
// candidate payloads, closes the monitoring window at T_h, picks p_hat = argmin l_p(T_h) and the
// controller chi(p_hat) (nearest library mass) for the next step, and updates the search.
// It sees only the measured state and the input applied: it has no access to any plant.
// Static memory: no heap after construction.
#pragma once

#include <array>
#include <cstdint>

#include "control/gait.h"
#include "supervisor/estimator_bank.h"
#include "supervisor/search_strategy.h"
#include "supervisor/settled_level.h"
#include "supervisor/supervisor_config.h"

namespace biped {

// What one monitoring window saw (for status messages and per-step reports).
struct WindowReport {
  int step = -1;  // the step whose window this was
  int count = 0;
  std::array<double, kMaxCandidates> candidates_kg{};
  std::array<double, kMaxCandidates> monitoring{};
  double p_hat_kg = 0.0;
  int next_controller = 0;
  bool at_edge = false;
  bool restarted = false;
};

class Supervisor {
 public:
  Supervisor(const GaitParameters* library, int count, const SupervisorConfig& config);

  // A new walk or a re-entry from safe mode: the search starts again from the full range.
  void reset(int active_controller);

  // At touchdown (and once at start): closes a window the step left open, applies the decision
  // (respecting the dwell time) and sets up this step's estimators. Returns the controller for
  // the step that starts now.
  int onStepStart();
  // Right after onStepStart, when the active controller walks a gait of another duration than its
  // library entry (a gait of the speed library): the monitoring window is window_fraction of it.
  void setStepDuration(double step_duration_s);

  // Every tick, after the control law: the measured state's model terms and velocity, and the
  // input applied until the next tick.
  void update(const DynamicsTerms<double>& terms, const Vec7<double>& qd, const Vec6<double>& u_applied, double dt);

  // The estimators' view of filtered velocities (EstimatorBank::setMeasurementFilter).
  void setMeasurementFilter(const LowPass2Coefficients* c) {
    bank_.setMeasurementFilter(c);
    filtered_ = c != nullptr;
  }
  // The robot's own bias of the estimate (its robot file, from commissioning: what the estimate
  // reads above a known load, at zero load): the estimators predict each candidate payload p with
  // bias + gain x p (the gain: SupervisorConfig::estimate_gain, the file's too), so the search,
  // p_hat and the controller's choice are in the true payload's range. 0: none, and then neither
  // the gain nor the mean over windows applies (no robot file, or another robot's).
  void setEstimateBias(double kg) {
    estimate_bias_kg_ = kg;
    estimate_gain_ = kg != 0.0 ? config_.estimate_gain : 1.0;
    average_windows_ = kg != 0.0 ? config_.estimate_average_windows : 1;
  }
  double estimateBias() const { return estimate_bias_kg_; }
  double estimateGain() const { return estimate_gain_; }
  int averageWindows() const { return average_windows_; }
  // Fit unknown friction per candidate (EstimatorBank::setActuatorFit), from the next step on.
  void setActuatorFit(bool on) { bank_.setActuatorFit(on); }
  const SupervisorConfig& config() const { return config_; }
  const EstimatorBank& bank() const { return bank_; }
  const WindowReport& lastWindow() const { return last_window_; }
  double pHat() const { return p_hat_; }
  bool atEdge() const { return at_edge_; }
  int activeController() const { return active_; }
  int nextController() const { return next_; }
  int restarts() const { return restarts_; }
  int step() const { return step_; }
  double windowLength() const { return window_s_; }
  double timeInStep() const { return time_in_step_; }
  bool windowClosed() const { return window_closed_; }
  // Index of the library mass nearest to p (ties to the lighter one).
  int nearestController(double p_kg) const;

 private:
  void closeWindow();
  // Re-adaptation: a settled search's winner with this level restarts the search.
  bool restartDue(double winner_level) const;
  void noteSettledLevel(double winner_level);
  double refineEstimate(int best) const;
  void startSearch();
  // The active mode's search (the one place that looks at the mode).
  SearchStrategy& strategy();

  const GaitParameters* library_;
  int library_count_;
  SupervisorConfig config_;
  EstimatorBank bank_;
  WindowReport last_window_;

  int active_ = 0;
  int next_ = 0;
  int steps_with_active_ = 0;
  int step_ = -1;
  double p_hat_ = 0.0;
  bool at_edge_ = false;
  double time_in_step_ = 0.0;
  double window_s_ = 0.0;
  bool window_closed_ = false;
  bool window_open_step_ = false;  // a window was opened for the current step
  bool filtered_ = false;          // velocities through the estimate's filter: settle after impact
  double estimate_bias_kg_ = 0.0;
  double estimate_gain_ = 1.0;
  int average_windows_ = 1;
  // The settled windows' estimates since the search (re)started, for the mean (a ring).
  static constexpr int kMaxAveragedWindows = 16;
  std::array<double, kMaxAveragedWindows> settled_estimates_{};
  int settled_estimates_count_ = 0;

  // Search state: one strategy a mode (static memory), and the settle/restart bookkeeping.
  FixedControllerSearch fixed_search_;
  RandomSwitching random_search_;
  BinarySearch binary_search_;
  BracketSearch bracket_search_;
  LibraryBank library_bank_;
  GramBank gram_bank_;
  bool settled_ = false;
  double settled_level_ = 0.0;   // exact velocities: the largest settled winner's level
  SettledLevel settled_levels_;  // estimating: the noise level of recent settled windows
  bool restart_pending_ = false;
  int restarts_ = 0;
  std::uint64_t rng_ = 1;
};

}  // namespace biped
