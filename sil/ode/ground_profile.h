// The ground under the toes: the plane z = 0 (default), or tilted by a slope, with height steps
// (PlantTruthErrors: slope_rad, step_every_m, segment_height_m). The height is a function of world
// x: g(x) = max(x, 0) tan(slope) + the height of the segment x is in, a step between segments being
// a ramp of step_ramp_m. Behind x = 0 (where the first stance toe stands) the ground is the plane
// z = 0, so the robot starts as on flat ground (the swing toe behind it is not buried on a
// downhill slope). The contact's normal is the profile's (-g'(x), 1) normalized.
#pragma once

#include <algorithm>
#include <cmath>

#include "model/coordinates.h"
#include "ode/ode_plant_options.h"

namespace biped::sim::ode {

class GroundProfile {
 public:
  GroundProfile() = default;
  explicit GroundProfile(const PlantTruthErrors& e)
      : tan_slope_(std::tan(e.slope_rad)), every_(e.step_every_m), ramp_(std::max(e.step_ramp_m, 1e-4)) {
    for (int i = 0; i < PlantTruthErrors::kMaxGroundSegments; ++i) heights_[i] = e.segment_height_m[i];
    flat_ = tan_slope_ == 0.0 && !(every_ > 0.0);
  }
  bool flat() const { return flat_; }

  // Height and slope dg/dx at world x.
  double height(double x) const {
    if (flat_) return 0.0;
    return tan_slope_ * std::max(x, 0.0) + stepHeight(x);
  }
  double slope(double x) const {
    if (flat_) return 0.0;
    double s = x > 0.0 ? tan_slope_ : 0.0;
    if (every_ > 0.0) {
      const int i = segment(x);
      const double into = x - i * every_;
      if (i > 0 && into < ramp_) s += (segmentHeight(i) - segmentHeight(i - 1)) / ramp_;
    }
    return s;
  }
  // The toe's height above the ground under it along the normal (positive above), and the toe in
  // ground-relative terms (x, height above the ground's point under it, vertically): the plane
  // z = 0's own values when flat.
  double clearance(const Vec2<double>& p) const {
    if (flat_) return p[1];
    return (p[1] - height(p[0])) / std::sqrt(1.0 + slope(p[0]) * slope(p[0]));
  }
  Vec2<double> relative(const Vec2<double>& p) const { return flat_ ? p : Vec2<double>(p[0], clearance(p)); }
  // Unit tangent (along +x) and normal (out of the ground) at x.
  Vec2<double> tangent(double x) const {
    const double s = slope(x), n = std::sqrt(1.0 + s * s);
    return Vec2<double>(1.0 / n, s / n);
  }
  Vec2<double> normal(double x) const {
    const double s = slope(x), n = std::sqrt(1.0 + s * s);
    return Vec2<double>(-s / n, 1.0 / n);
  }

 private:
  int segment(double x) const {
    if (!(every_ > 0.0) || x < every_) return 0;
    return std::min(static_cast<int>(std::floor(x / every_)), PlantTruthErrors::kMaxGroundSegments - 1);
  }
  double segmentHeight(int i) const { return heights_[i]; }
  double stepHeight(double x) const {
    if (!(every_ > 0.0)) return 0.0;
    const int i = segment(x);
    const double into = x - i * every_;
    if (i > 0 && into < ramp_) return segmentHeight(i - 1) + (segmentHeight(i) - segmentHeight(i - 1)) * into / ramp_;
    return segmentHeight(i);
  }

  double tan_slope_ = 0.0, every_ = 0.0, ramp_ = 0.02;
  double heights_[PlantTruthErrors::kMaxGroundSegments] = {};
  bool flat_ = true;
};

}  // namespace biped::sim::ode
