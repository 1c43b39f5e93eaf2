// How each supervisor mode searches (docs/supervisor.md, "Modes"): the candidates of a step and
// what a closed window does to the search. One small type a mode; the Supervisor holds one of
// each (static memory) and asks the active one, instead of switching on the mode throughout.
#pragma once

#include <array>

#include "control/gait.h"
#include "supervisor/estimator_bank.h"
#include "supervisor/supervisor_config.h"

namespace biped {

class SearchStrategy {
 public:
  virtual ~SearchStrategy() = default;
  // The search starts from the full range (reset, or a re-adaptation restart).
  virtual void start() {}
  // This step's candidate masses; returns how many (0: no estimators this step).
  virtual int candidates(double* out) const = 0;
  // A closed window's winner (bank index); true when the search has converged with it.
  virtual bool onWindow(const EstimatorBank& /*bank*/, int /*best*/) { return false; }
  // p_hat refined between grid points by the parabola through the winner's neighbours.
  virtual bool refinesEstimate() const { return false; }
  // The search can settle, and a settled search restarts on a rising monitoring signal.
  virtual bool restarts() const { return false; }
  // A uniformly random controller every step instead of a decision (the dwell campaign).
  virtual bool switchesRandomly() const { return false; }
};

// off: one fixed controller, no estimators.
class FixedControllerSearch final : public SearchStrategy {
 public:
  int candidates(double*) const override { return 0; }
};

// random: no estimators, a random controller each step.
class RandomSwitching final : public SearchStrategy {
 public:
  int candidates(double*) const override { return 0; }
  bool switchesRandomly() const override { return true; }
};

// binary (the paper's): {a, b, c} = {0, 400, 200} g; then a <- winner, b <- second, c <- their
// midpoint while it is a library mass, else the set is kept (settled).
class BinarySearch final : public SearchStrategy {
 public:
  BinarySearch(const GaitParameters* library, int count) : library_(library), count_(count) {}
  void start() override;
  int candidates(double* out) const override;
  bool onWindow(const EstimatorBank& bank, int best) override;
  bool restarts() const override { return true; }

 private:
  const GaitParameters* library_;
  int count_;
  std::array<double, 3> triple_{};
};

// bracket (default): the winner and its two neighbours at a spacing that halves each step down to
// the minimum (200, 100, 50 g); settled once a window at the minimum spacing has closed.
class BracketSearch final : public SearchStrategy {
 public:
  explicit BracketSearch(const SupervisorConfig& config)
      : start_spacing_(config.bracket_start_spacing_kg), min_spacing_(config.bracket_min_spacing_kg) {}
  void start() override;
  int candidates(double* out) const override;
  bool onWindow(const EstimatorBank& bank, int best) override;
  bool refinesEstimate() const override { return true; }
  bool restarts() const override { return true; }

 private:
  double start_spacing_, min_spacing_;  // copies: a copied Supervisor must not point at the old one
  double center_ = 0.2, spacing_ = 0.2;
};

// bank9: one estimator per library mass, every step.
class LibraryBank final : public SearchStrategy {
 public:
  LibraryBank(const GaitParameters* library, int count) : library_(library), count_(count) {}
  int candidates(double* out) const override;
  bool refinesEstimate() const override { return true; }

 private:
  const GaitParameters* library_;
  int count_;
};

// bank401: one estimator per gram of [0, 400] g, every step.
class GramBank final : public SearchStrategy {
 public:
  int candidates(double* out) const override;
};

}  // namespace biped
