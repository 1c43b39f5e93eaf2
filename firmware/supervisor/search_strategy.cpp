#include "supervisor/search_strategy.h"

#include <algorithm>
#include <cmath>

#include "model/robot_parameters.h"

namespace biped {

namespace {
constexpr double kMassTolerance = 1e-9;
bool sameMass(double a, double b) { return std::abs(a - b) < kMassTolerance; }
}  // namespace

void BinarySearch::start() {
  triple_ = {params::kPayloadMin_kg, params::kPayloadMax_kg, 0.5 * (params::kPayloadMin_kg + params::kPayloadMax_kg)};
}

int BinarySearch::candidates(double* out) const {
  std::copy(triple_.begin(), triple_.end(), out);
  return 3;
}

bool BinarySearch::onWindow(const EstimatorBank& bank, int best) {
  const int n = bank.count();
  const int second = bank.second();
  const double a = bank.candidate(best), b = bank.candidate(second);
  double third = 0.0;
  for (int i = 0; i < n; ++i)
    if (i != best && i != second) third = bank.candidate(i);
  const double c = 0.5 * (a + b);
  bool in_grid = false;
  for (int r = 0; r < count_; ++r) in_grid = in_grid || sameMass(library_[r].nominal_payload_kg, c);
  const bool refine = in_grid && !sameMass(c, a) && !sameMass(c, b);
  triple_ = {a, b, refine ? c : third};
  return !refine;  // the set did not change: converged
}

void BracketSearch::start() {
  center_ = 0.5 * (params::kPayloadMin_kg + params::kPayloadMax_kg);
  spacing_ = start_spacing_;
}

int BracketSearch::candidates(double* out) const {
  // Three candidates centred on the winner, shifted to stay inside [min, max].
  const double lo = params::kPayloadMin_kg, hi = params::kPayloadMax_kg, h = spacing_;
  const double c = std::clamp(center_, lo + h, hi - h);
  out[0] = c - h;
  out[1] = c;
  out[2] = c + h;
  return 3;
}

bool BracketSearch::onWindow(const EstimatorBank& bank, int best) {
  const bool was_at_min = spacing_ <= min_spacing_ + kMassTolerance;
  center_ = bank.candidate(best);  // the search stays on the grid
  spacing_ = std::max(0.5 * spacing_, min_spacing_);
  return was_at_min;
}

int LibraryBank::candidates(double* out) const {
  for (int r = 0; r < count_; ++r) out[r] = library_[r].nominal_payload_kg;
  return count_;
}

int GramBank::candidates(double* out) const {
  for (int g = 0; g < kMaxCandidates; ++g) out[g] = 1e-3 * g;
  return kMaxCandidates;
}

}  // namespace biped
