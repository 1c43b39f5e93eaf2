// The free numbers of a gait design and how they map to Bezier coefficients.
//
// x[0..5]: the pre-impact configuration: theta-, stance knee, swing knee, torso pitch, shoulder,
//          elbow. The hips follow from both toes being on the ground (so alpha_M is exact).
// x[6..]:  alpha_k, k = 2 .. M-1, for the six outputs (x[6 + 6 (k - 2) + i]).
// alpha_0 and alpha_1 are not free: impact invariance gives them from alpha_M and alpha_{M-1}.
#pragma once

namespace biped::hzd {

inline constexpr int kImpactVariables = 6;
inline int numDesignVariables(int degree) { return kImpactVariables + 6 * (degree - 2); }
inline int alphaIndex(int k, int output) { return kImpactVariables + 6 * (k - 2) + output; }

enum ImpactVariable : int {
  kThetaMinus = 0,
  kStanceKneeMinus = 1,
  kSwingKneeMinus = 2,
  kTorsoMinus = 3,
  kShoulderMinus = 4,
  kElbowMinus = 5,
};

}  // namespace biped::hzd
