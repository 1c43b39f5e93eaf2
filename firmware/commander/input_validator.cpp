#include "commander/input_validator.h"

#include <cmath>

#include "model/robot_parameters.h"

namespace biped {

const char* dropReasonName(DropReason r) {
  static const char* names[kNumDropReasons] = {"decode",     "not_finite", "out_of_range", "stale_time",
                                               "repeated_seq", "old_seq",  "wrong_size",   "other",
                                               "seq_jump",   "utime_jump", "resyncing", "unauthenticated"};
  return names[static_cast<int>(r)];
}

namespace {

// Physical ranges with a margin beyond the joint limits (a sensor reading past them is garbage).
constexpr double kMargin = 0.4;
constexpr double kMaxJointRate = 60.0;  // rad/s
constexpr double kMaxTorsoPitch = 1.6;  // rad
constexpr double kMaxGyroRate = 35.0;   // rad/s: just beyond a 2000 deg/s gyro's full scale (34.9)
constexpr double kMaxAccel = 160.0;     // m/s^2: just beyond a 16 g accelerometer's full scale (156.9)
constexpr std::int64_t kMaxUtime = 1'000'000'000'000'000;  // 31 years of sensor time, in us

bool inRange(const SensedState& s) {
  using namespace params;
  const double lo[kNumPhysicalJoints] = {kHipMin_rad, kKneeMin_rad, kHipMin_rad, kKneeMin_rad, kShoulderMin_rad, kElbowMin_rad};
  const double hi[kNumPhysicalJoints] = {kHipMax_rad, kKneeMax_rad, kHipMax_rad, kKneeMax_rad, kShoulderMax_rad, kElbowMax_rad};
  for (int j = 0; j < kNumPhysicalJoints; ++j) {
    if (s.joint_position[j] < lo[j] - kMargin || s.joint_position[j] > hi[j] + kMargin) return false;
    if (std::abs(s.joint_velocity[j]) > kMaxJointRate) return false;
  }
  return std::abs(s.torso_pitch) <= kMaxTorsoPitch && std::abs(s.torso_pitch_rate) <= kMaxGyroRate &&
         std::abs(s.accel[0]) <= kMaxAccel && std::abs(s.accel[1]) <= kMaxAccel;
}

bool finite(const SensedState& s) {
  for (int j = 0; j < kNumPhysicalJoints; ++j)
    if (!std::isfinite(s.joint_position[j]) || !std::isfinite(s.joint_velocity[j])) return false;
  return std::isfinite(s.torso_pitch) && std::isfinite(s.torso_pitch_rate) && std::isfinite(s.accel[0]) &&
         std::isfinite(s.accel[1]) && std::isfinite(s.time_s);
}

}  // namespace

std::int64_t InputValidator::totalDrops() const {
  std::int64_t d = 0;
  for (int r = 0; r < kNumDropReasons; ++r) d += drops(static_cast<DropReason>(r));
  return d;
}

DropReason InputValidator::ordering(const Last& last, const ReceivedState& s) {
  if (s.seq == last.seq) return DropReason::kRepeatedSeq;
  if (s.seq < last.seq) return DropReason::kOldSeq;
  if (s.utime <= last.utime) return DropReason::kStaleTime;
  // Accepted seq and utime are positive, so these differences cannot overflow.
  const std::int64_t wall = s.received_ns > last.received_ns ? s.received_ns - last.received_ns : 0;
  const std::int64_t seq_step = s.seq - last.seq;
  if (seq_step > kSeqSlack + wall / kMinPeriodNs) return DropReason::kSeqJump;
  // seq_step is now bounded by the wall time (a year at 10 kHz is 3e11): the product fits.
  if (s.utime - last.utime > seq_step * kMaxTickUs + kUtimeSlackUs) return DropReason::kUtimeJump;
  return DropReason::kOther;
}

bool InputValidator::resync(const ReceivedState& s) {
  const Last here{s.seq, s.utime, s.received_ns};
  if (candidate_count_ > 0 && ordering(candidate_, s) == DropReason::kOther) {
    ++candidate_count_;
  } else {
    candidate_count_ = 1;
  }
  candidate_ = here;
  if (candidate_count_ < kResyncMessages) return false;
  candidate_count_ = 0;
  resyncs_.fetch_add(1, std::memory_order_relaxed);
  return true;
}

bool InputValidator::accept(const ReceivedState& s) {
  DropReason reason = DropReason::kOther;
  if (!finite(s.state)) {
    reason = DropReason::kNotFinite;
  } else if (!inRange(s.state) || s.utime <= 0 || s.utime > kMaxUtime || s.seq <= 0) {
    reason = DropReason::kOutOfRange;
  } else if (have_last_) {
    reason = ordering(last_, s);
    const bool stale = s.received_ns - last_.received_ns > resync_after_ns_;
    if (reason != DropReason::kOther && stale) {
      reason = resync(s) ? DropReason::kOther : DropReason::kResyncing;
    } else if (reason == DropReason::kOther) {
      candidate_count_ = 0;  // the current stream goes on
    }
  }
  if (reason != DropReason::kOther) {
    countDrop(reason);
    return false;
  }
  have_last_ = true;
  last_ = Last{s.seq, s.utime, s.received_ns};
  accepted_.fetch_add(1, std::memory_order_relaxed);
  return true;
}

}  // namespace biped
