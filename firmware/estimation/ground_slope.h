// The ground's slope along the walk, from the toe line at each touchdown (docs/estimation.md,
// "Slopes"; auto takes it off the toe line only beyond the level band). The toe line gives the pitch that
// puts both toes at one height: on a slope that is the pitch plus the slope (the line between the toes is the ground's,
// not the horizon's), while the IMU gives the pitch plus its mounting offset. Only their difference is observable, so
// the slope is estimated only where the offset is known (a robot file, or learned on level ground): a scalar random
// walk, one step a touchdown, updated from the toe line's disagreement with the pitch filter. Static memory, no
// allocation.
#pragma once

#include <cmath>
#include <cstring>

namespace biped {

struct GroundSlopeSettings {
  // The slope is estimated (--ground-slope auto or estimate); level (the default): the toe line is
  // the horizon and the slope is not estimated. auto is not the default yet: the harsh robot's IMU
  // takes the odd flat touchdown beyond the band, so its flat walks would change
  // (docs/robustness.md, "Slopes and steps").
  bool enabled = false;
  // The slope is taken off the toe line only while its estimate is beyond this (auto): below it the
  // toe line is the horizon, as on level ground, so a walk on flat ground is the level walk bit for
  // bit. 0.5 degrees: the level assumption walks uphill to 0.5 degrees and falls from 0.75
  // (docs/robustness.md, the map's uphill axis). 0: always (estimate).
  double apply_above_rad = kAutoApplyAbove_rad;
  double initial_sigma = 0.052;  // rad: the rated terrain, +-3 degrees (issue 20)
  // rad a step: the ground may change between touchdowns (a 1 cm height step over a 0.45 m step
  // tilts that step's toe line by 0.022 rad; a ramp's start, by its slope).
  double step_sigma = 0.01;
  double gate_sigmas = 5.0;  // a toe line this many sigmas off the predicted slope is an outlier

  static constexpr double kAutoApplyAbove_rad = 0.5 * 3.14159265358979323846 / 180.0;
};
// "auto", "estimate" or "level" (GroundSlopeSettings::enabled and apply_above_rad).
inline bool parseGroundSlope(const char* text, GroundSlopeSettings& s) {
  if (std::strcmp(text, "level") == 0) {
    s.enabled = false;
  } else if (std::strcmp(text, "estimate") == 0) {
    s.enabled = true;
    s.apply_above_rad = 0.0;
  } else if (std::strcmp(text, "auto") == 0) {
    s.enabled = true;
    s.apply_above_rad = GroundSlopeSettings::kAutoApplyAbove_rad;
  } else {
    return false;
  }
  return true;
}
inline const char* groundSlopeName(const GroundSlopeSettings& s) {
  return !s.enabled ? "level" : s.apply_above_rad > 0.0 ? "auto" : "estimate";
}

class GroundSlope {
 public:
  explicit GroundSlope(const GroundSlopeSettings& s = GroundSlopeSettings{}) : s_(s) { reset(); }

  void reset() {
    slope_ = 0.0;
    var_ = s_.initial_sigma * s_.initial_sigma;
  }

  // A touchdown's toe line: innovation = the toe line's pitch minus the filter's (variance
  // pitch_var), toe_var its own noise. False for an outlier (the slope only predicts, so a lasting
  // change opens the gate on later steps).
  bool update(double innovation, double pitch_var, double toe_var) {
    const double prior = var_ + s_.step_sigma * s_.step_sigma;
    const double innovation_var = prior + pitch_var + toe_var;
    const double nu = innovation - slope_;
    var_ = prior;
    if (!std::isfinite(nu) || std::abs(nu) > s_.gate_sigmas * std::sqrt(innovation_var)) return false;
    const double k = prior / innovation_var;
    slope_ += k * nu;
    var_ = (1.0 - k) * prior;
    return true;
  }

  double slope() const { return slope_; }  // rad, the toe line's pitch minus the torso's
  // The estimate is beyond the level band (GroundSlopeSettings::apply_above_rad): the toe line is
  // then taken as the ground's, not the horizon.
  bool applies() const { return s_.enabled && (s_.apply_above_rad <= 0.0 || std::abs(slope_) > s_.apply_above_rad); }
  double variance() const { return var_; }
  const GroundSlopeSettings& settings() const { return s_; }

 private:
  GroundSlopeSettings s_;
  double slope_ = 0.0;
  double var_ = 0.0;
};

}  // namespace biped
