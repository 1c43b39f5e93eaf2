#include "reference/reference_plant.h"

#include <algorithm>
#include <cmath>

#include "sensing/joint_map.h"

namespace biped::plant {

ReferencePlant::ReferencePlant(ReferencePlantOptions options, PayloadSchedule payload)
    : options_(options), payload_(std::move(payload)) {
  reset(Vec7<double>::Zero(), Vec7<double>::Zero());
}

void ReferencePlant::reset(const Vec7<double>& q, const Vec7<double>& qd, Leg stance) {
  q_ = q;
  qd_ = qd;
  k1_valid_ = false;
  stance_ = stance;
  time_ = 0.0;
  step_start_ = 0.0;
  stance_toe_x_ = 0.0;
  steps_.clear();
  failure_ = Failure{};
  current_ = StepRecord{};
  current_.payload_kg = payload_.massAtStep(0);
}

ReferencePlant::State ReferencePlant::derivative(const State& x, const ModelTorqueLaw& law) const {
  const Vec6<double> u = law(x.q, x.qd);  // motor torques; the joints get them less friction
  const Vec7<double> qdd = forwardDynamics<double>(x.q, x.qd, Vec6<double>(u - nominalJointFriction(x.qd)), current_.payload_kg);
  double power = 0.0;
  for (int i = 0; i < kNumActuated; ++i) power += std::abs(u[i] * x.qd[i]);
  return {x.qd, qdd, power, u.squaredNorm()};
}

ReferencePlant::State ReferencePlant::rk4(const State& x, const State& k1, double h, const ModelTorqueLaw& law) const {
  auto axpy = [](const State& a, double c, const State& k) {
    return State{a.q + c * k.q, a.qd + c * k.qd, a.energy + c * k.energy, a.u2 + c * k.u2};
  };
  const State k2 = derivative(axpy(x, h / 2, k1), law);
  const State k3 = derivative(axpy(x, h / 2, k2), law);
  const State k4 = derivative(axpy(x, h, k3), law);
  State y = x;
  y.q += h / 6 * (k1.q + 2 * k2.q + 2 * k3.q + k4.q);
  y.qd += h / 6 * (k1.qd + 2 * k2.qd + 2 * k3.qd + k4.qd);
  y.energy += h / 6 * (k1.energy + 2 * k2.energy + 2 * k3.energy + k4.energy);
  y.u2 += h / 6 * (k1.u2 + 2 * k2.u2 + 2 * k3.u2 + k4.u2);
  return y;
}

namespace {
Vec2<double> swingToe(const Vec7<double>& q) {
  return pointPosition<double>(pinned::kSwingToe, LinkTrig<double>(q, Vec7<double>::Zero()));
}
}  // namespace

void ReferencePlant::substep(const ModelTorqueLaw& law, double h) {
  // A change within the step (PayloadSchedule): the state stays, so the payload joins or leaves
  // moving with the hand, as in the ODE plant (sil/ode/ode_plant.cpp).
  const double payload = payload_.massAt(current_.k, time_ - step_start_);
  if (payload != current_.payload_kg) {
    current_.payload_kg = payload;
    k1_valid_ = false;  // computed with the old payload
  }
  const State x0{q_, qd_, 0.0, 0.0};
  // The first RK4 stage is the derivative at x0: the end of the last substep's check computed it
  // (same law, same state), and every trial step of the touchdown search below shares it.
  const State k1 = k1_valid_ ? k1_ : derivative(x0, law);
  k1_valid_ = false;
  State x1 = rk4(x0, k1, h, law);
  const Vec2<double> toe0 = swingToe(x0.q), toe1 = swingToe(x1.q);
  double taken = h;
  bool impact = false;
  if (toe1[1] <= 0.0 && toe0[1] > 0.0) {
    if (toe1[0] <= 0.0) {
      fail("swing foot scuffed the ground behind the stance foot");
      return;
    }
    // The touchdown lies in (lo, hi], toe height z(lo) > 0 >= z(hi). Regula falsi with the Illinois
    // modification (superlinear on the smooth toe height) until the toe is within kTouchdownToe_m
    // below the ground at hi or the bracket is below kTouchdownTime_s; bisection's 48 halvings
    // reached the same point with 48 RK4 steps; this takes 3 (every touchdown of a 40-step walk).
    double lo = 0.0, hi = h, z_lo = toe0[1], z_hi = toe1[1];
    int side = 0;
    for (int i = 0; i < kMaxTouchdownIterations && -z_hi > kTouchdownToe_m && hi - lo > kTouchdownTime_s; ++i) {
      double t = lo + (hi - lo) * z_lo / (z_lo - z_hi);
      if (!(t > lo && t < hi)) t = 0.5 * (lo + hi);
      const State x = rk4(x0, k1, t, law);
      const double z = swingToe(x.q)[1];
      if (z > 0.0) {
        lo = t;
        z_lo = z;
        if (side == -1) z_hi *= 0.5;
        side = -1;
      } else {
        hi = t;
        z_hi = z;
        x1 = x;
        if (side == 1) z_lo *= 0.5;
        side = 1;
      }
    }
    taken = hi;
    impact = true;
  } else if (toe1[1] < -1e-6) {
    fail("swing foot below the ground (the old stance foot did not lift off)");
    return;
  }
  q_ = x1.q;
  qd_ = x1.qd;
  time_ += taken;
  current_.energy_J += x1.energy;
  current_.u2 += x1.u2;
  checkStep(law);
  if (failure_.failed) return;
  if (impact) {
    applyImpact();
    if (!failure_.failed && h - taken > 1e-12) substep(law, h - taken);
  }
}

void ReferencePlant::checkStep(const ModelTorqueLaw& law) {
  const Vec6<double> u = law(q_, qd_);
  const StanceSolution<double> s =
      solveStance<double>(q_, qd_, Vec6<double>(u - nominalJointFriction(qd_)), current_.payload_kg);
  // The next substep's first RK4 stage (derivative() at this state with this law), kept.
  double power = 0.0;
  for (int i = 0; i < kNumActuated; ++i) power += std::abs(u[i] * qd_[i]);
  k1_ = State{qd_, s.qdd, power, u.squaredNorm()};
  k1_valid_ = true;
  const double fx = s.ground_reaction[0], fz = s.ground_reaction[1];
  current_.min_normal_force_N = std::min(current_.min_normal_force_N, fz);
  if (fz > 0.0) current_.max_friction_ratio = std::max(current_.max_friction_ratio, std::abs(fx) / fz);
  current_.max_abs_torque_Nm = std::max(current_.max_abs_torque_Nm, u.cwiseAbs().maxCoeff());
  if (time_ - step_start_ <= sim::kTouchdownWindow_s)
    current_.touchdown_peak_torque_Nm = std::max(current_.touchdown_peak_torque_Nm, u.cwiseAbs().maxCoeff());
  const LinkTrig<double> t(q_, qd_);
  const Vec2<double> toe = pointPosition<double>(pinned::kSwingToe, t);
  if (std::abs(toe[0]) <= options_.clearance_window_m)
    current_.min_swing_clearance_m = std::min(current_.min_swing_clearance_m, toe[1]);
  if (fz <= 0.0) return fail("stance foot lift-off (normal force " + std::to_string(fz) + " N)");
  if (std::abs(fx) > options_.friction_mu * fz) return fail("stance foot slip (friction ratio " + std::to_string(std::abs(fx) / fz) + ")");
  if (pointPosition<double>(pinned::kHip, t)[1] < options_.min_hip_height_m) return fail("fall: hip too low");
  if (std::abs(q_[kTorsoPitch]) > options_.max_torso_pitch_rad) return fail("fall: torso pitch beyond limit");
  if (time_ - step_start_ > options_.max_step_duration_s) return fail("stall: step took too long");
}

void ReferencePlant::applyImpact() {
  const Vec2<double> toe = swingToe(q_);
  const ImpactResult<double> r = impactMap<double>(q_, qd_, current_.payload_kg);
  if (r.impulse[1] <= 0.0) return fail("impact impulse would pull the foot into the ground");
  if (r.friction_ratio > options_.friction_mu) return fail("swing foot slips at impact");
  if (r.old_stance_toe_velocity[1] < 0.0) return fail("old stance foot does not lift off after impact");
  current_.duration_s = time_ - step_start_;
  current_.length_m = toe[0];
  current_.start_time_s = step_start_;
  current_.impact_friction_ratio = r.friction_ratio;
  current_.q_post = r.q_post;
  current_.qd_post = r.qd_post;
  steps_.push_back(current_);
  stance_toe_x_ += toe[0];
  stance_ = otherLeg(stance_);
  q_ = r.q_post;
  qd_ = r.qd_post;
  k1_valid_ = false;
  step_start_ = time_;
  const int k = current_.k + 1;
  current_ = StepRecord{};
  current_.k = k;
  current_.payload_kg = payload_.massAtStep(k);
  if (on_step_) on_step_(steps_.back());
}

void ReferencePlant::fail(const std::string& reason) {
  if (failure_.failed) return;
  failure_ = Failure{true, reason, time_};
}

void ReferencePlant::advance(const ModelTorqueLaw& law, double duration) {
  k1_valid_ = false;  // another law (a new held command) than the one the last check used
  double remaining = duration;
  while (remaining > 1e-12 && !failure_.failed) {
    const double h = std::min(options_.dt_s, remaining);
    substep(law, h);
    remaining -= h;
  }
}

void ReferencePlant::advanceHeld(const MotorCommand& command, double duration) {
  const ModelTorqueLaw held = [this, &command](const Vec7<double>&, const Vec7<double>&) {
    Vec6<double> u;
    for (int c = 0; c < kNumActuated; ++c) u[c] = command.torque[physicalIndex(c, stance_)];
    return u;
  };
  advance(held, duration);
}

SensedState ReferencePlant::sense() const {
  SensedState s;
  s.time_s = time_;
  for (int c = 0; c < kNumActuated; ++c) {
    s.joint_position[physicalIndex(c, stance_)] = q_[c];
    s.joint_velocity[physicalIndex(c, stance_)] = qd_[c];
  }
  s.torso_pitch = q_[kTorsoPitch];
  s.torso_pitch_rate = qd_[kTorsoPitch];
  s.foot_contact[stance_] = true;
  // A swing toe touches only at or below the plane: that is where its impact is applied. (A
  // tolerance here once reported contact a hair above the plane, before the impact: the firmware
  // then relabelled its legs a tick early and the robot fell, at 327 g on the reference plant.)
  s.foot_contact[otherLeg(stance_)] = swingToe(q_)[1] <= 0.0;
  return s;
}

Vec2<double> ReferencePlant::hipPosition() const {
  Vec2<double> hip = pointPosition<double>(pinned::kHip, LinkTrig<double>(q_, qd_));
  hip[0] += stance_toe_x_;
  return hip;
}

}  // namespace biped::plant
