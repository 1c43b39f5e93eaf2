// The pinned model's M and h against independent formulations: M as the Hessian of a kinetic
// energy summed body by body, h from a finite-difference Lagrangian, and the affine payload form
// against a model that carries the payload as an ordinary body (through the extended model).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "model/model.h"
#include "support/random_state.h"

namespace biped {
namespace {

// T summed over bodies from point velocities: a second code path, independent of the K-form.
double bodyKineticEnergy(const Vec7<double>& q, const Vec7<double>& qd, double p) {
  const LinkTrig<double> t(q, qd);
  double T = 0.0;
  for (const BodyDescription& b : kBodies) {
    const Vec2<double> v = pointVelocity<double>(fromStanceToe(b.com_from_hip), t);
    T += 0.5 * b.mass_kg * v.squaredNorm() + 0.5 * b.inertia_kgm2 * t.omega[b.link] * t.omega[b.link];
  }
  T += 0.5 * p * pointVelocity<double>(pinned::kHand, t).squaredNorm();
  // Each rotor spins at N times the relative rate of the two links its joint connects.
  auto rotor = [&](const ActuatorParameters& a, LinkId child, LinkId parent) {
    const double w = a.gear_ratio * (t.omega[child] - t.omega[parent]);
    return 0.5 * a.rotor_inertia_kgm2 * w * w;
  };
  T += rotor(params::kLegActuator, kStanceFemur, kTorso) + rotor(params::kLegActuator, kStanceTibia, kStanceFemur) +
       rotor(params::kLegActuator, kSwingFemur, kTorso) + rotor(params::kLegActuator, kSwingTibia, kSwingFemur) +
       rotor(params::kArmActuator, kUpperArm, kTorso) + rotor(params::kArmActuator, kForearm, kUpperArm);
  return T;
}

double bodyPotentialEnergy(const Vec7<double>& q, double p) {
  const LinkTrig<double> t(q, Vec7<double>::Zero());
  double V = 0.0;
  for (const BodyDescription& b : kBodies)
    V += b.mass_kg * params::kGravity * pointPosition<double>(fromStanceToe(b.com_from_hip), t)[1];
  return V + p * params::kGravity * pointPosition<double>(pinned::kHand, t)[1];
}

TEST(MassMatrix, SymmetricPositiveDefiniteAtRandomStates) {
  test::StateSampler sampler(1);
  for (int n = 0; n < 200; ++n) {
    const test::RandomState s = sampler.next();
    const double p = sampler.uniform(0.0, 0.4);
    const Mat7<double> M = computeDynamicsTerms<double>(s.q, s.qd).M(p);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    Eigen::SelfAdjointEigenSolver<Mat7<double>> eig(M);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 1e-3);
  }
}

TEST(MassMatrix, EqualsHessianOfBodyKineticEnergy) {
  test::StateSampler sampler(2);
  for (int n = 0; n < 20; ++n) {
    const test::RandomState s = sampler.next();
    const double p = sampler.uniform(0.0, 0.4);
    const Mat7<double> M = computeDynamicsTerms<double>(s.q, s.qd).M(p);
    // T is exactly quadratic in qd, so a central second difference is exact up to round-off.
    const double e = 1e-2;
    for (int i = 0; i < 7; ++i) {
      for (int j = 0; j < 7; ++j) {
        Vec7<double> di = Vec7<double>::Unit(i) * e, dj = Vec7<double>::Unit(j) * e;
        const double hij = (bodyKineticEnergy(s.q, s.qd + di + dj, p) - bodyKineticEnergy(s.q, s.qd + di - dj, p) -
                            bodyKineticEnergy(s.q, s.qd - di + dj, p) + bodyKineticEnergy(s.q, s.qd - di - dj, p)) /
                           (4 * e * e);
        EXPECT_NEAR(M(i, j), hij, 1e-9 * (1.0 + std::abs(hij))) << "i=" << i << " j=" << j;
      }
    }
  }
}

TEST(Bias, MatchesFiniteDifferenceLagrangian) {
  // h = Mdot qd - dT/dq + dV/dq, each term by central differences in q.
  test::StateSampler sampler(3);
  const double e = 1e-6;
  for (int n = 0; n < 20; ++n) {
    const test::RandomState s = sampler.next();
    const double p = sampler.uniform(0.0, 0.4);
    Vec7<double> mdot_qd = Vec7<double>::Zero(), dT = Vec7<double>::Zero(), dV = Vec7<double>::Zero();
    for (int i = 0; i < 7; ++i) {
      const Vec7<double> d = Vec7<double>::Unit(i) * e;
      const Mat7<double> dM_dqi =
          (computeDynamicsTerms<double>(s.q + d, s.qd).M(p) - computeDynamicsTerms<double>(s.q - d, s.qd).M(p)) /
          (2 * e);
      mdot_qd += dM_dqi * s.qd * s.qd[i];
      dT[i] = (bodyKineticEnergy(s.q + d, s.qd, p) - bodyKineticEnergy(s.q - d, s.qd, p)) / (2 * e);
      dV[i] = (bodyPotentialEnergy(s.q + d, p) - bodyPotentialEnergy(s.q - d, p)) / (2 * e);
    }
    const DynamicsTerms<double> terms = computeDynamicsTerms<double>(s.q, s.qd);
    const Vec7<double> expected = mdot_qd - dT + dV;
    EXPECT_LT((terms.h(p) - expected).cwiseAbs().maxCoeff(), 1e-5 * (1.0 + expected.cwiseAbs().maxCoeff()));
    EXPECT_LT((terms.G(p) - dV).cwiseAbs().maxCoeff(), 1e-5 * (1.0 + dV.cwiseAbs().maxCoeff()));
    EXPECT_NEAR(potentialEnergy<double>(s.q, p), bodyPotentialEnergy(s.q, p), 1e-10);
  }
}

TEST(Payload, AffineDecompositionMatchesPayloadAsBody) {
  // Reduce the extended model, whose mass distribution holds the payload as a body, to the pinned
  // coordinates: qd_e = Tq qd, M = Tq^T M_e Tq, h = Tq^T (h_e + M_e [0; Jhip-dot qd]).
  test::StateSampler sampler(4);
  for (int n = 0; n < 50; ++n) {
    const test::RandomState s = sampler.next();
    const double p = sampler.uniform(0.0, 0.4);
    const LinkTrig<double> t(s.q, s.qd);
    const ExtendedTerms<double> e = computeExtendedTerms<double>(t, p);
    Eigen::Matrix<double, 9, 7> Tq;
    Tq.topRows<7>().setIdentity();
    Tq.bottomRows<2>() = pointJacobian<double>(pinned::kHip, t);
    Vec9<double> bias_acc = Vec9<double>::Zero();
    bias_acc.tail<2>() = pointBiasAcceleration<double>(pinned::kHip, t);
    const Mat7<double> M_reduced = Tq.transpose() * e.M * Tq;
    const Vec7<double> h_reduced = Tq.transpose() * (e.h + e.M * bias_acc);

    const DynamicsTerms<double> d = computeDynamicsTerms<double>(t);
    EXPECT_LT((d.M(p) - M_reduced).cwiseAbs().maxCoeff(), 1e-11);
    EXPECT_LT((d.h(p) - h_reduced).cwiseAbs().maxCoeff(), 1e-10);
    // M1 = Jh^T Jh exactly.
    EXPECT_LT((d.M1 - d.hand_jacobian.transpose() * d.hand_jacobian).cwiseAbs().maxCoeff(), 1e-15);
    // Affine: the midpoint of two payloads is the payload of the midpoint.
    const double p2 = sampler.uniform(0.0, 0.4);
    EXPECT_LT((d.h(0.5 * (p + p2)) - 0.5 * (d.h(p) + d.h(p2))).cwiseAbs().maxCoeff(), 1e-11);
  }
}

TEST(GroundReaction, NewtonFormMatchesExtendedModelMultiplier) {
  // The reaction from F = m (a_com + g) against the Lagrange multiplier of the extended model
  // with the stance toe constrained.
  test::StateSampler sampler(5);
  for (int n = 0; n < 50; ++n) {
    const test::RandomState s = sampler.next();
    const double p = sampler.uniform(0.0, 0.4);
    Vec6<double> u;
    for (int i = 0; i < 6; ++i) u[i] = sampler.uniform(-30.0, 30.0);
    const StanceSolution<double> stance = solveStance<double>(s.q, s.qd, u, p);

    const LinkTrig<double> t(s.q, s.qd);
    const ExtendedTerms<double> e = computeExtendedTerms<double>(t, p);
    const Mat29<double> E = extendedPointJacobian<double>(hip_relative::kStanceToe, t);
    const Vec2<double> Edot_qd = pointBiasAcceleration<double>(hip_relative::kStanceToe, t);
    Vec9<double> Bu = Vec9<double>::Zero();
    Bu.head<6>() = u;
    Eigen::Matrix<double, 11, 11> kkt = Eigen::Matrix<double, 11, 11>::Zero();
    kkt.topLeftCorner<9, 9>() = e.M;
    kkt.block<9, 2>(0, 9) = -E.transpose();
    kkt.block<2, 9>(9, 0) = E;
    Eigen::Matrix<double, 11, 1> rhs;
    rhs.head<9>() = Bu - e.h;
    rhs.tail<2>() = -Edot_qd;
    const Eigen::Matrix<double, 11, 1> sol = kkt.fullPivLu().solve(rhs);
    EXPECT_LT((sol.tail<2>() - stance.ground_reaction).cwiseAbs().maxCoeff(), 1e-8 * (1 + sol.tail<2>().norm()));
    EXPECT_LT((sol.head<7>() - stance.qdd).cwiseAbs().maxCoeff(), 1e-8 * (1 + stance.qdd.norm()));
  }
}

TEST(Kinematics, JacobianAndBiasAccelerationMatchFiniteDifferences) {
  test::StateSampler sampler(6);
  const PointCoefficients points[] = {pinned::kHand, pinned::kSwingToe, pinned::kHip, centerOfMassCoefficients(0.2)};
  for (int n = 0; n < 20; ++n) {
    const test::RandomState s = sampler.next();
    for (const PointCoefficients& pt : points) {
      const LinkTrig<double> t(s.q, s.qd);
      const Mat27<double> J = pointJacobian<double>(pt, t);
      const double e = 1e-6;
      const Vec2<double> v_fd = (pointPosition<double>(pt, LinkTrig<double>(s.q + e * s.qd, s.qd)) -
                                 pointPosition<double>(pt, LinkTrig<double>(s.q - e * s.qd, s.qd))) /
                                (2 * e);
      EXPECT_LT((J * s.qd - v_fd).norm(), 1e-7);
      EXPECT_LT((pointVelocity<double>(pt, t) - J * s.qd).norm(), 1e-12);
      const Vec2<double> a_fd = (pointJacobian<double>(pt, LinkTrig<double>(s.q + e * s.qd, s.qd)) -
                                 pointJacobian<double>(pt, LinkTrig<double>(s.q - e * s.qd, s.qd))) *
                                s.qd / (2 * e);
      EXPECT_LT((pointBiasAcceleration<double>(pt, t) - a_fd).norm(), 1e-6);
    }
  }
}

}  // namespace
}  // namespace biped
