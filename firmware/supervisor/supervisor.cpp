#include "supervisor/supervisor.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "model/robot_parameters.h"

namespace biped {

const char* supervisorModeName(SupervisorMode m) {
  switch (m) {
    case SupervisorMode::kOff:
      return "off";
    case SupervisorMode::kBinary:
      return "binary";
    case SupervisorMode::kBracket:
      return "bracket";
    case SupervisorMode::kBank9:
      return "bank9";
    case SupervisorMode::kBank401:
      return "bank401";
    case SupervisorMode::kRandom:
      return "random";
  }
  return "?";
}

bool parseSupervisorMode(const char* text, SupervisorMode& out) {
  for (SupervisorMode m : {SupervisorMode::kOff, SupervisorMode::kBinary, SupervisorMode::kBracket,
                           SupervisorMode::kBank9, SupervisorMode::kBank401, SupervisorMode::kRandom}) {
    if (std::strcmp(text, supervisorModeName(m)) == 0) {
      out = m;
      return true;
    }
  }
  return false;
}

namespace {

constexpr double kMassTolerance = 1e-9;
bool sameMass(double a, double b) { return std::abs(a - b) < kMassTolerance; }

// xorshift64*: deterministic, no state beyond one word.
std::uint64_t nextRandom(std::uint64_t& s) {
  s ^= s >> 12;
  s ^= s << 25;
  s ^= s >> 27;
  return s * 2685821657736338717ull;
}

}  // namespace

Supervisor::Supervisor(const GaitParameters* library, int count, const SupervisorConfig& config)
    : library_(library),
      library_count_(count),
      config_(config),
      binary_search_(library, count),
      bracket_search_(config),
      library_bank_(library, count) {
  reset(config.mode == SupervisorMode::kOff ? config.fixed_controller : 0);
}

int Supervisor::nearestController(double p) const {
  int best = 0;
  for (int r = 1; r < library_count_; ++r)
    if (std::abs(library_[r].nominal_payload_kg - p) < std::abs(library_[best].nominal_payload_kg - p) - kMassTolerance)
      best = r;
  return best;
}

void Supervisor::reset(int active_controller) {
  active_ = std::clamp(active_controller, 0, library_count_ - 1);
  next_ = active_;
  steps_with_active_ = 0;
  step_ = -1;
  time_in_step_ = 0.0;
  window_closed_ = false;
  window_open_step_ = false;
  restarts_ = 0;
  rng_ = config_.random_seed == 0 ? 0x9E3779B97F4A7C15ull : config_.random_seed;
  p_hat_ = library_[active_].nominal_payload_kg;
  at_edge_ = false;
  last_window_ = WindowReport{};
  startSearch();
}

SearchStrategy& Supervisor::strategy() {
  switch (config_.mode) {
    case SupervisorMode::kOff:
      return fixed_search_;
    case SupervisorMode::kRandom:
      return random_search_;
    case SupervisorMode::kBinary:
      return binary_search_;
    case SupervisorMode::kBracket:
      return bracket_search_;
    case SupervisorMode::kBank9:
      return library_bank_;
    case SupervisorMode::kBank401:
      return gram_bank_;
  }
  return fixed_search_;
}

void Supervisor::startSearch() {
  strategy().start();
  settled_estimates_count_ = 0;
  settled_ = false;
  settled_level_ = 0.0;
  settled_levels_.reset();
  restart_pending_ = false;
}

// Exact velocities (the paper's setting): 20 x the settled level, whose signal is ~1e-8 against
// ~1e-2 for a 50 g error. Estimating, the settled level is the noise level (~2e-4 under the
// realistic profile, its 50 g neighbours only ~2x that), so the threshold is a multiple of the
// measured level itself, without the exact model's floor.
bool Supervisor::restartDue(double winner_level) const {
  if (!filtered_) return winner_level > std::max(config_.restart_factor * settled_level_, config_.restart_floor);
  return winner_level > config_.restart_noise_factor * settled_levels_.median();
}

void Supervisor::noteSettledLevel(double winner_level) {
  settled_level_ = std::max(settled_level_, winner_level);
  settled_levels_.add(winner_level);
}

int Supervisor::onStepStart() {
  if (step_ >= 0 && window_open_step_ && !window_closed_) closeWindow();  // step shorter than T_h
  ++step_;
  // Apply the decision, at most one switch per dwell period.
  if (strategy().switchesRandomly())
    next_ = static_cast<int>(nextRandom(rng_) % static_cast<std::uint64_t>(library_count_));
  if (step_ > 0 && next_ != active_ && steps_with_active_ >= config_.dwell_steps) {
    active_ = next_;
    steps_with_active_ = 0;
  }
  ++steps_with_active_;
  if (restart_pending_) {
    startSearch();
    ++restarts_;
  }
  double candidates[kMaxCandidates];
  const int n = strategy().candidates(candidates);
  bank_.reset(candidates, n, estimate_bias_kg_, estimate_gain_);
  time_in_step_ = 0.0;
  window_s_ = config_.window_fraction * library_[active_].step_duration_s;
  window_closed_ = false;
  window_open_step_ = n > 0;
  return active_;
}

void Supervisor::setStepDuration(double step_duration_s) {
  if (std::isfinite(step_duration_s) && step_duration_s > 0.0) window_s_ = config_.window_fraction * step_duration_s;
}

void Supervisor::update(const DynamicsTerms<double>& terms, const Vec7<double>& qd, const Vec6<double>& u_applied,
                        double dt) {
  if (bank_.count() == 0) return;
  const double settle = filtered_ ? config_.filtered_settle_s : 0.0;
  const bool settled = time_in_step_ >= settle;
  bank_.update(terms, qd, u_applied, dt, config_.lambda, !window_closed_ && settled);
  if (!settled && time_in_step_ + dt >= settle) bank_.clearErrors();  // the window starts now
  time_in_step_ += dt;
  if (!window_closed_ && time_in_step_ >= window_s_) closeWindow();
}

// l_p grows like (p - p*)^2 near the true mass: the vertex of the parabola through three equally
// spaced candidates around the winner (the winner and its neighbours, or the two next to it when
// it is at the end of the set) places p_hat between grid points, within half a spacing of the
// winner and inside the admissible range. Without it, masses 1 g from a grid midpoint (24 g,
// 74 g) are decided by the signal's asymmetry (a heavier wrong candidate looks closer): 26 g off.
double Supervisor::refineEstimate(int best) const {
  const double m0 = bank_.candidate(best);
  auto nearestOnSide = [&](double from, int side) {  // the next candidate beyond `from`
    int found = -1;
    for (int i = 0; i < bank_.count(); ++i) {
      const double m = bank_.candidate(i);
      if (side * (m - from) > kMassTolerance && (found < 0 || side * (m - bank_.candidate(found)) < 0)) found = i;
    }
    return found;
  };
  int left = nearestOnSide(m0, -1), mid = best, right = nearestOnSide(m0, +1);
  if (left < 0 && right >= 0) {
    mid = right;
    left = best;
    right = nearestOnSide(bank_.candidate(mid), +1);
  } else if (right < 0 && left >= 0) {
    mid = left;
    right = best;
    left = nearestOnSide(bank_.candidate(mid), -1);
  }
  if (left < 0 || right < 0) return m0;
  const double xm = bank_.candidate(mid), h = xm - bank_.candidate(left);
  if (h <= 0.0 || std::abs((bank_.candidate(right) - xm) - h) > 1e-9) return m0;
  const double a = bank_.monitoring(left), b = bank_.monitoring(mid), c = bank_.monitoring(right);
  const double curvature = a - 2.0 * b + c;
  if (!(curvature > 0.0)) return m0;
  const double vertex = xm + 0.5 * h * (a - c) / curvature;
  return std::clamp(std::clamp(vertex, m0 - 0.5 * h, m0 + 0.5 * h), params::kPayloadMin_kg, params::kPayloadMax_kg);
}

void Supervisor::closeWindow() {
  window_closed_ = true;
  const int n = bank_.count();
  if (n == 0) return;
  bank_.finishWindow();
  const int best = bank_.argmin();
  p_hat_ = bank_.candidate(best);
  SearchStrategy& search = strategy();
  if (search.refinesEstimate()) p_hat_ = refineEstimate(best);
  const double winner_level = bank_.monitoring(best);

  bool restarted = false;
  bool settled_window = false;  // this window's candidates were the settled search's
  if (search.restarts()) {
    if (settled_) {
      if (restartDue(winner_level)) {
        restart_pending_ = true;
        restarted = true;
      } else {
        noteSettledLevel(winner_level);
        settled_window = true;
      }
    }
    if (!restarted && search.onWindow(bank_, best) && !settled_) {
      settled_ = true;
      settled_level_ = winner_level;
      settled_levels_.add(winner_level);
      settled_window = true;
    }
  }
  // The robot file's mean over settled windows: the estimate of a payload the search has settled on
  // is the mean of its last windows' (a restart starts again from this window's own).
  if (average_windows_ > 1 && settled_window) {
    settled_estimates_[settled_estimates_count_ % kMaxAveragedWindows] = p_hat_;
    ++settled_estimates_count_;
    const int used = std::min({settled_estimates_count_, average_windows_, kMaxAveragedWindows});
    double sum = 0.0;
    for (int i = 1; i <= used; ++i) sum += settled_estimates_[(settled_estimates_count_ - i) % kMaxAveragedWindows];
    p_hat_ = sum / used;
  }
  at_edge_ = sameMass(p_hat_, params::kPayloadMin_kg) || sameMass(p_hat_, params::kPayloadMax_kg);
  next_ = nearestController(p_hat_);
  // Hysteresis: a new controller must be closer to p_hat than the active one by a margin, so an
  // estimate hovering at the midpoint between two library masses does not flip between them.
  if (next_ != active_ &&
      std::abs(p_hat_ - library_[active_].nominal_payload_kg) - std::abs(p_hat_ - library_[next_].nominal_payload_kg) <
          config_.switch_hysteresis_kg)
    next_ = active_;

  WindowReport& w = last_window_;
  w.step = step_;
  w.count = n;
  for (int i = 0; i < n; ++i) {
    w.candidates_kg[i] = bank_.candidate(i);
    w.monitoring[i] = bank_.monitoring(i);
  }
  w.p_hat_kg = p_hat_;
  w.next_controller = next_;
  w.at_edge = at_edge_;
  w.restarted = restarted;
}

}  // namespace biped
