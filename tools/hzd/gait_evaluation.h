// A gait's periodic orbit on the hybrid zero dynamics, evaluated from its design variables.
// Templated on the scalar so Ceres can differentiate it (Jets) and the tools can report it.
//
// On the zero dynamics q_a = hd(theta); with sigma the angular momentum about the stance toe
// (row 6 of M qd, theta being a rigid rotation about the toe) and kappa = -dV/dtheta,
// zeta = sigma^2 / 2 obeys d zeta / d theta = I(theta) kappa(theta), I = (M dq/dtheta)_6.
// One step maps zeta- to zeta-' = delta^2 zeta- + K, K = integral of I kappa; the impact scales
// sigma by delta. The periodic orbit is zeta-* = K / (1 - delta^2) and the restricted Poincare
// multiplier is delta^2. Joint friction acts only on the actuated coordinates, so it leaves the
// zero dynamics alone and only adds to the motor torques.
#pragma once

#include <cmath>
#include <vector>

#include "control/bezier.h"
#include "control/phase.h"
#include "hzd/design_settings.h"
#include "hzd/gait_variables.h"
#include "model/model.h"

namespace biped::hzd {

// clang-tidy 14 reports __i0/__i1 here: they are the loop indices clang itself makes up for the
// implicit copy/move of alpha[][] when S is a Jet (not trivially copyable); llvm/llvm-project#50006.
template <typename S>
// NOLINTNEXTLINE(bugprone-reserved-identifier): false positive on compiler-generated names.
struct GaitShape {
  int degree = 5;
  S alpha[kNumActuated][kMaxBezierDegree + 1];
  S theta_plus, theta_minus;
  Vec7<S> q_minus, qd_minus;  // qd for unit theta rate
  ImpactResult<S> impact;     // applied to (q_minus, qd_minus)
  S delta;                    // sigma+ / sigma-
  S step_length;
  S hip_height_ratio;  // hip height / swing leg length at impact (< 1 needed)
};

template <typename S>
struct OrbitSample {
  S s, theta, zeta, dtheta, ddtheta, inertia, kappa;
  Vec7<S> q, qd, qdd;
  Vec6<S> u;
  Vec2<S> ground_reaction;
  Vec2<S> swing_toe, swing_toe_velocity;
  S hand_ahead_of_hip;
};

template <typename S>
struct OrbitEvaluation {
  GaitShape<S> shape;
  std::vector<OrbitSample<S>> samples;  // 2N+1, uniform in s
  S zeta_minus{}, multiplier{}, duration{}, cost_u2{}, speed{};
  S theta_rate_minus{};  // at touchdown, on the orbit
};

// Builds the Bezier coefficients and the impact from the design variables.
template <typename S>
GaitShape<S> buildShape(const S* x, int degree, double payload, double rotor_scale) {
  using std::acos;
  using std::cos;
  using std::sin;
  GaitShape<S> g;
  g.degree = degree;
  const double leg = params::kFemurBody.length_m + params::kTibiaBody.length_m;
  const S theta_minus = x[kThetaMinus];
  const S knee_st = x[kStanceKneeMinus], knee_sw = x[kSwingKneeMinus], torso = x[kTorsoMinus];
  const S stance_len = S(leg) * cos(S(0.5) * knee_st);
  const S swing_len = S(leg) * cos(S(0.5) * knee_sw);
  const S hip_x = stance_len * sin(theta_minus), hip_z = stance_len * cos(theta_minus);
  g.hip_height_ratio = hip_z / swing_len;
  // Clamped so the evaluation stays defined; the ratio is constrained below 1 separately.
  const S ratio = g.hip_height_ratio < S(0.9999) ? g.hip_height_ratio : S(0.9999);
  const S theta_swing = -acos(ratio);  // swing toe ahead of the hip
  g.step_length = hip_x - swing_len * sin(theta_swing);

  Vec7<S>& q = g.q_minus;
  q[kStanceKnee] = knee_st;
  q[kSwingKnee] = knee_sw;
  q[kTorsoPitch] = torso;
  q[kShoulder] = x[kShoulderMinus];
  q[kElbow] = x[kElbowMinus];
  q[kStanceHip] = theta_minus - torso - S(0.5) * knee_st;
  q[kSwingHip] = theta_swing - torso - S(0.5) * knee_sw;
  g.theta_minus = theta_minus;
  g.theta_plus = theta_swing;  // after relabelling, the old swing leg's angle
  const S span = g.theta_minus - g.theta_plus;
  const S m(static_cast<double>(degree));

  for (int i = 0; i < kNumActuated; ++i) {
    g.alpha[i][degree] = q[i];
    for (int k = 2; k < degree; ++k) g.alpha[i][k] = x[alphaIndex(k, i)];
  }
  // Pre-impact velocity for unit theta rate: dq_a/dtheta = M (alpha_M - alpha_{M-1}) / span.
  Vec7<S>& qd = g.qd_minus;
  for (int i = 0; i < kNumActuated; ++i) qd[i] = m * (g.alpha[i][degree] - g.alpha[i][degree - 1]) / span;
  qd[kTorsoPitch] = S(1.0) - qd[kStanceHip] - S(0.5) * qd[kStanceKnee];

  g.impact = impactMap<S>(q, qd, payload, rotor_scale);
  const S dtheta_plus = stanceLegAngle<S>(g.impact.qd_post);
  for (int i = 0; i < kNumActuated; ++i) {
    g.alpha[i][0] = g.impact.q_post[i];
    g.alpha[i][1] = g.alpha[i][0] + span / m * g.impact.qd_post[i] / dtheta_plus;
  }
  const DynamicsTerms<S> pre = computeDynamicsTerms<S>(q, qd, rotor_scale);
  const DynamicsTerms<S> post = computeDynamicsTerms<S>(g.impact.q_post, g.impact.qd_post, rotor_scale);
  const S sigma_minus = (pre.M(payload) * qd)[kTorsoPitch];
  const S sigma_plus = (post.M(payload) * g.impact.qd_post)[kTorsoPitch];
  g.delta = sigma_plus / sigma_minus;
  return g;
}

// Configuration and its theta-derivatives at phase s: q, dq/dtheta, d2q/dtheta2.
template <typename S>
void configurationAt(const GaitShape<S>& g, const S& s, Vec7<S>& q, Vec7<S>& a, Vec7<S>& b) {
  const S span = g.theta_minus - g.theta_plus;
  const S theta = g.theta_plus + s * span;
  for (int i = 0; i < kNumActuated; ++i) {
    const BezierValue<S> v = bezier<S>(g.alpha[i], g.degree, s);
    q[i] = v.value;
    a[i] = v.d1 / span;
    b[i] = v.d2 / (span * span);
  }
  q[kTorsoPitch] = torsoPitchForTheta<S>(theta, q[kStanceHip], q[kStanceKnee]);
  a[kTorsoPitch] = S(1.0) - a[kStanceHip] - S(0.5) * a[kStanceKnee];
  b[kTorsoPitch] = -b[kStanceHip] - S(0.5) * b[kStanceKnee];
}

template <typename S>
OrbitEvaluation<S> evaluateOrbit(const S* x, const DesignSettings& cfg) {
  using std::sqrt;
  OrbitEvaluation<S> ev;
  ev.shape = buildShape<S>(x, cfg.degree, cfg.payload_kg, cfg.rotor_scale);
  const GaitShape<S>& g = ev.shape;
  const double p = cfg.payload_kg;
  const int n = 2 * cfg.intervals + 1;
  ev.samples.resize(n);
  const S span = g.theta_minus - g.theta_plus;

  // Pass 1: geometry and the zero-dynamics integrand at every sample.
  std::vector<Mat7<S>> mass(n);
  std::vector<Vec7<S>> velocity_product(n), gravity(n);
  std::vector<S> integrand(n);
  for (int j = 0; j < n; ++j) {
    OrbitSample<S>& smp = ev.samples[j];
    smp.s = S(static_cast<double>(j) / (n - 1));
    smp.theta = g.theta_plus + smp.s * span;
    Vec7<S> a, b;
    configurationAt<S>(g, smp.s, smp.q, a, b);
    const DynamicsTerms<S> t = computeDynamicsTerms<S>(smp.q, a, cfg.rotor_scale);  // rates for unit theta rate
    mass[j] = t.M(p);
    gravity[j] = t.G(p);
    velocity_product[j] = t.h(p) - gravity[j];  // C(q, a) a
    smp.qd = a;                                 // scaled by theta rate in pass 2
    smp.qdd = b;                                // idem (the b part)
    smp.inertia = (mass[j] * a)[kTorsoPitch];
    smp.kappa = -gravity[j][kTorsoPitch];
    integrand[j] = smp.inertia * smp.kappa;
  }
  // Cumulative Simpson over interval pairs; the odd sample uses the quadratic's first half.
  std::vector<S> cumulative(n);
  cumulative[0] = S(0.0);
  const S h = span / S(static_cast<double>(cfg.intervals));
  for (int k = 0; k + 2 < n; k += 2) {
    cumulative[k + 1] =
        cumulative[k] + h / S(24.0) * (S(5.0) * integrand[k] + S(8.0) * integrand[k + 1] - integrand[k + 2]);
    cumulative[k + 2] = cumulative[k] + h / S(6.0) * (integrand[k] + S(4.0) * integrand[k + 1] + integrand[k + 2]);
  }
  const S K = cumulative[n - 1];
  ev.multiplier = g.delta * g.delta;
  ev.zeta_minus = K / (S(1.0) - ev.multiplier);
  const S zeta_plus = ev.multiplier * ev.zeta_minus;

  // Pass 2: rates, accelerations, torques and reactions along the orbit.
  std::vector<S> inv_rate(n), u2(n);
  const PointCoefficients com = centerOfMassCoefficients(p);
  const double mass_total = pinnedMassDistribution().mass_kg + p;
  for (int j = 0; j < n; ++j) {
    OrbitSample<S>& smp = ev.samples[j];
    smp.zeta = zeta_plus + cumulative[j];
    const S zeta_safe = smp.zeta > S(1e-8) ? smp.zeta : S(1e-8);
    smp.dtheta = sqrt(S(2.0) * zeta_safe) / smp.inertia;
    const Vec7<S> a = smp.qd, b = smp.qdd;
    const S w2 = smp.dtheta * smp.dtheta;
    smp.ddtheta =
        -(w2 * ((mass[j] * b)[kTorsoPitch] + velocity_product[j][kTorsoPitch]) + gravity[j][kTorsoPitch]) / smp.inertia;
    smp.qd = a * smp.dtheta;
    smp.qdd = a * smp.ddtheta + b * w2;
    const Vec7<S> generalized = mass[j] * smp.qdd + velocity_product[j] * w2 + gravity[j];
    // Motor torques: the joint torques plus the nominal friction the control law compensates.
    smp.u = generalized.template head<kNumActuated>() + nominalJointFriction(smp.qd);
    const LinkTrig<S> trig(smp.q, smp.qd);
    Vec2<S> a_com = pointJacobian<S>(com, trig) * smp.qdd + pointBiasAcceleration<S>(com, trig);
    a_com[1] += S(params::kGravity);
    smp.ground_reaction = S(mass_total) * a_com;
    smp.swing_toe = pointPosition<S>(pinned::kSwingToe, trig);
    smp.swing_toe_velocity = pointVelocity<S>(pinned::kSwingToe, trig);
    smp.hand_ahead_of_hip = pointPosition<S>(pinned::kHand, trig)[0] - pointPosition<S>(pinned::kHip, trig)[0];
    inv_rate[j] = S(1.0) / smp.dtheta;
    u2[j] = smp.u.squaredNorm() * inv_rate[j];
  }
  ev.duration = S(0.0);
  ev.cost_u2 = S(0.0);
  for (int k = 0; k + 2 < n; k += 2) {
    ev.duration += h / S(6.0) * (inv_rate[k] + S(4.0) * inv_rate[k + 1] + inv_rate[k + 2]);
    ev.cost_u2 += h / S(6.0) * (u2[k] + S(4.0) * u2[k + 1] + u2[k + 2]);
  }
  ev.speed = g.step_length / ev.duration;
  ev.theta_rate_minus = ev.samples[n - 1].dtheta;
  return ev;
}

}  // namespace biped::hzd
