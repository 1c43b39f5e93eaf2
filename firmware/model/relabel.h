// Swapping the roles of the legs at touchdown. Every leg angle is relative to the torso, so the
// relabelling is a pure permutation (and its own inverse); torso and arm are untouched.
#pragma once

#include "model/coordinates.h"

namespace biped {

template <typename S>
Vec7<S> relabelLegs(const Vec7<S>& x) {
  Vec7<S> r = x;
  r[kStanceHip] = x[kSwingHip];
  r[kStanceKnee] = x[kSwingKnee];
  r[kSwingHip] = x[kStanceHip];
  r[kSwingKnee] = x[kStanceKnee];
  return r;
}

}  // namespace biped
