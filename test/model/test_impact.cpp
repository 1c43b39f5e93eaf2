// The impact map: dissipative, the new stance toe stops, angular momentum about the impact point
// is conserved, and relabelling is an involution.
#include <gtest/gtest.h>

#include "model/model.h"
#include "support/random_state.h"

namespace biped {
namespace {

// Angular momentum about a world point (x, z) from the extended velocity; y-axis, sign as angles.
double angularMomentumAbout(const LinkTrig<double>& t, const Vec9<double>& v, const Vec2<double>& hip_pos,
                            const Vec2<double>& point, double p) {
  const Vec2<double> hip_vel = v.tail<2>();
  LinkTrig<double> tv = t;
  tv.omega = linkAngles<double>(Vec7<double>(v.head<7>()));
  double L = 0.0;
  auto add_point = [&](const PointCoefficients& c, double m) {
    const Vec2<double> r = hip_pos + pointPosition<double>(c, tv) - point;
    const Vec2<double> vel = hip_vel + pointVelocity<double>(c, tv);
    L += m * (r[1] * vel[0] - r[0] * vel[1]);
  };
  for (const BodyDescription& b : kBodies) {
    add_point(b.com_from_hip, b.mass_kg);
    L += b.inertia_kgm2 * tv.omega[b.link];
  }
  add_point(hip_relative::kHand, p);
  return L;
}

// A pre-impact state: legs spread, swing toe at the ground ahead, moving down and forward.
test::RandomState preImpactState(test::StateSampler& sampler) {
  test::RandomState s = sampler.next();
  const double half = sampler.uniform(0.15, 0.35);
  s.q[kTorsoPitch] = sampler.uniform(-0.2, 0.2);
  s.q[kStanceKnee] = sampler.uniform(0.0, 0.3);
  s.q[kSwingKnee] = s.q[kStanceKnee];
  s.q[kStanceHip] = -s.q[kTorsoPitch] - half - 0.5 * s.q[kStanceKnee];
  s.q[kSwingHip] = -s.q[kTorsoPitch] + half - 0.5 * s.q[kSwingKnee];
  return s;
}

TEST(Impact, DissipatesStopsNewStanceToeAndConservesAngularMomentum) {
  test::StateSampler sampler(21);
  for (int n = 0; n < 200; ++n) {
    const test::RandomState s = preImpactState(sampler);
    const double p = sampler.uniform(0.0, 0.4);
    const ImpactResult<double> r = impactMap<double>(s.q, s.qd, p);
    const LinkTrig<double> t(s.q, s.qd);

    const Vec9<double> v_pre = extendedVelocity<double>(t, s.qd);
    const ExtendedTerms<double> e = computeExtendedTerms<double>(t, p);
    const double T_pre = 0.5 * v_pre.dot(e.M * v_pre);
    const double T_post = 0.5 * r.qd_extended_post.dot(e.M * r.qd_extended_post);
    EXPECT_LE(T_post, T_pre * (1 + 1e-12));
    // The pinned model after relabelling sees the same kinetic energy.
    EXPECT_NEAR(kineticEnergy<double>(r.q_post, r.qd_post, p), T_post, 1e-9 * (1 + T_post));

    const Vec2<double> new_toe_vel = extendedPointJacobian<double>(hip_relative::kSwingToe, t) * r.qd_extended_post;
    EXPECT_LT(new_toe_vel.norm(), 1e-10);

    const Vec2<double> hip = pointPosition<double>(pinned::kHip, t);
    const Vec2<double> impact_point = hip + pointPosition<double>(hip_relative::kSwingToe, t);
    const double L_pre = angularMomentumAbout(t, v_pre, hip, impact_point, p);
    const double L_post = angularMomentumAbout(t, r.qd_extended_post, hip, impact_point, p);
    EXPECT_NEAR(L_post, L_pre, 1e-9 * (1 + std::abs(L_pre)));

    // Signed by the normal impulse: negative flags a toe that would be pulled into the ground.
    EXPECT_NEAR(r.friction_ratio, std::abs(r.impulse[0]) / r.impulse[1], 1e-12);
    EXPECT_LT(
        (r.old_stance_toe_velocity - extendedPointJacobian<double>(hip_relative::kStanceToe, t) * r.qd_extended_post)
            .norm(),
        1e-12);
  }
}

TEST(Impact, ImpulseMatchesMomentumChange) {
  test::StateSampler sampler(22);
  for (int n = 0; n < 50; ++n) {
    const test::RandomState s = preImpactState(sampler);
    const double p = sampler.uniform(0.0, 0.4);
    const ImpactResult<double> r = impactMap<double>(s.q, s.qd, p);
    const LinkTrig<double> t(s.q, s.qd);
    const ExtendedTerms<double> e = computeExtendedTerms<double>(t, p);
    // Linear momentum rows of the extended model: the hip-translation rows of M_e qd_e.
    const Vec2<double> dP = (e.M * (r.qd_extended_post - extendedVelocity<double>(t, s.qd))).tail<2>();
    EXPECT_LT((dP - r.impulse).norm(), 1e-9 * (1 + r.impulse.norm()));
  }
}

TEST(Relabel, TwiceIsIdentityAndSwapsLegs) {
  test::StateSampler sampler(23);
  const test::RandomState s = sampler.next();
  EXPECT_EQ(relabelLegs<double>(relabelLegs<double>(s.q)), s.q);
  const Vec7<double> r = relabelLegs<double>(s.q);
  EXPECT_EQ(r[kStanceHip], s.q[kSwingHip]);
  EXPECT_EQ(r[kSwingKnee], s.q[kStanceKnee]);
  EXPECT_EQ(r[kTorsoPitch], s.q[kTorsoPitch]);
  EXPECT_EQ(r[kElbow], s.q[kElbow]);
  // Relabelled configuration: the old swing toe is the new origin, the old stance toe is the new swing toe.
  const LinkTrig<double> t(s.q, s.qd), tr(r, s.qd);
  const Vec2<double> old_swing = pointPosition<double>(pinned::kSwingToe, t);
  EXPECT_LT((pointPosition<double>(pinned::kSwingToe, tr) + old_swing).norm(), 1e-12);
}

}  // namespace
}  // namespace biped
