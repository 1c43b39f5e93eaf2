// Generalized coordinates, links and fixed-size types of the planar model.
//
// Model coordinates q (7, single support, stance toe pinned):
//   0 stance hip   (stance femur relative to torso)
//   1 stance knee  (stance tibia relative to stance femur; flexion positive)
//   2 swing hip    (swing femur relative to torso)
//   3 swing knee   (swing tibia relative to swing femur; flexion positive)
//   4 shoulder     (upper arm relative to torso)
//   5 elbow        (forearm relative to upper arm; bending the hand forward is negative)
//   6 torso pitch  (absolute, from vertical; unactuated)
// Every angle is a rotation about +y (into the page when x points right, z up): a positive angle
// tilts the rotated link's upward axis toward +x. All zero: standing straight, legs and arm hanging.
// Extended coordinates (9, for impacts): q followed by the hip's x and z.
#pragma once

#include <Eigen/Core>

namespace biped {

inline constexpr int kNumCoords = 7;
inline constexpr int kNumActuated = 6;
inline constexpr int kNumExtended = 9;
inline constexpr int kNumLinks = 7;

enum Coord : int {
  kStanceHip = 0,
  kStanceKnee = 1,
  kSwingHip = 2,
  kSwingKnee = 3,
  kShoulder = 4,
  kElbow = 5,
  kTorsoPitch = 6,
};

enum LinkId : int {
  kTorso = 0,
  kStanceFemur = 1,
  kStanceTibia = 2,
  kSwingFemur = 3,
  kSwingTibia = 4,
  kUpperArm = 5,
  kForearm = 6,
};

template <typename S>
using Vec2 = Eigen::Matrix<S, 2, 1>;
template <typename S>
using Vec6 = Eigen::Matrix<S, 6, 1>;
template <typename S>
using Vec7 = Eigen::Matrix<S, 7, 1>;
template <typename S>
using Vec9 = Eigen::Matrix<S, 9, 1>;
template <typename S>
using Mat2 = Eigen::Matrix<S, 2, 2>;
template <typename S>
using Mat7 = Eigen::Matrix<S, 7, 7>;
template <typename S>
using Mat9 = Eigen::Matrix<S, 9, 9>;
template <typename S>
using Mat27 = Eigen::Matrix<S, 2, 7>;
template <typename S>
using Mat29 = Eigen::Matrix<S, 2, 9>;
template <typename S>
using Mat72 = Eigen::Matrix<S, 7, 2>;

// kLinkAngle[link][coord]: absolute link angle = sum over coords of this times q.
inline constexpr int kLinkAngle[kNumLinks][kNumCoords] = {
    {0, 0, 0, 0, 0, 0, 1},  // torso
    {1, 0, 0, 0, 0, 0, 1},  // stance femur
    {1, 1, 0, 0, 0, 0, 1},  // stance tibia
    {0, 0, 1, 0, 0, 0, 1},  // swing femur
    {0, 0, 1, 1, 0, 0, 1},  // swing tibia
    {0, 0, 0, 0, 1, 0, 1},  // upper arm
    {0, 0, 0, 0, 1, 1, 1},  // forearm
};

// Absolute link angles (or rates) from coordinates (or rates).
template <typename S>
Vec7<S> linkAngles(const Vec7<S>& q) {
  Vec7<S> phi;
  phi[kTorso] = q[kTorsoPitch];
  phi[kStanceFemur] = q[kTorsoPitch] + q[kStanceHip];
  phi[kStanceTibia] = phi[kStanceFemur] + q[kStanceKnee];
  phi[kSwingFemur] = q[kTorsoPitch] + q[kSwingHip];
  phi[kSwingTibia] = phi[kSwingFemur] + q[kSwingKnee];
  phi[kUpperArm] = q[kTorsoPitch] + q[kShoulder];
  phi[kForearm] = phi[kUpperArm] + q[kElbow];
  return phi;
}

// Maps a link-space generalized force (one entry per link angle) to coordinates: A^T x.
template <typename S>
Vec7<S> linkToCoordForce(const Vec7<S>& x) {
  Vec7<S> f;
  f[kStanceHip] = x[kStanceFemur] + x[kStanceTibia];
  f[kStanceKnee] = x[kStanceTibia];
  f[kSwingHip] = x[kSwingFemur] + x[kSwingTibia];
  f[kSwingKnee] = x[kSwingTibia];
  f[kShoulder] = x[kUpperArm] + x[kForearm];
  f[kElbow] = x[kForearm];
  f[kTorsoPitch] = x.sum();
  return f;
}

// A^T X A for a link-space matrix X.
template <typename S>
Mat7<S> linkToCoordMatrix(const Mat7<S>& x) {
  Mat7<S> half;  // A^T X
  for (int c = 0; c < kNumLinks; ++c) half.col(c) = linkToCoordForce<S>(x.col(c));
  Mat7<S> out;  // (A^T (A^T X)^T)^T = A^T X A
  for (int r = 0; r < kNumCoords; ++r) out.row(r) = linkToCoordForce<S>(half.row(r).transpose()).transpose();
  return out;
}

}  // namespace biped
