// Energy behaviour of the pinned model under RK4 (0.1 ms, 2 s): passive motion conserves T + V;
// with torques, T + V changes by the work the torques do.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "model/model.h"
#include "support/random_state.h"

namespace biped {
namespace {

struct Augmented {
  Vec7<double> q, qd;
  double work;
};

using TorqueLaw = std::function<Vec6<double>(double, const Vec7<double>&, const Vec7<double>&)>;

Augmented derivative(const Augmented& x, double t, double p, const TorqueLaw& law) {
  const Vec6<double> u = law(t, x.q, x.qd);
  const StanceSolution<double> s = solveStance<double>(x.q, x.qd, u, p);
  return {x.qd, s.qdd, u.dot(x.qd.head<6>())};
}

Augmented axpy(const Augmented& x, double a, const Augmented& k) {
  return {x.q + a * k.q, x.qd + a * k.qd, x.work + a * k.work};
}

Augmented rk4Step(const Augmented& x, double t, double dt, double p, const TorqueLaw& law) {
  const Augmented k1 = derivative(x, t, p, law);
  const Augmented k2 = derivative(axpy(x, dt / 2, k1), t + dt / 2, p, law);
  const Augmented k3 = derivative(axpy(x, dt / 2, k2), t + dt / 2, p, law);
  const Augmented k4 = derivative(axpy(x, dt, k3), t + dt, p, law);
  Augmented y = x;
  y.q += dt / 6 * (k1.q + 2 * k2.q + 2 * k3.q + k4.q);
  y.qd += dt / 6 * (k1.qd + 2 * k2.qd + 2 * k3.qd + k4.qd);
  y.work += dt / 6 * (k1.work + 2 * k2.work + 2 * k3.work + k4.work);
  return y;
}

double totalEnergy(const Augmented& x, double p) {
  return kineticEnergy<double>(x.q, x.qd, p) + potentialEnergy<double>(x.q, p);
}

// Runs 2 s and returns the worst |E(t) - E(0) - W(t)| relative to the energy scale.
double worstRelativeBalance(const test::RandomState& s0, double p, const TorqueLaw& law) {
  Augmented x{s0.q, s0.qd, 0.0};
  const double e0 = totalEnergy(x, p);
  const double scale = std::abs(e0) + kineticEnergy<double>(x.q, x.qd, p) + 1.0;
  const double dt = 1e-4;
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    x = rk4Step(x, k * dt, dt, p, law);
    if (k % 100 == 99) worst = std::max(worst, std::abs(totalEnergy(x, p) - e0 - x.work) / scale);
  }
  return worst;
}

TEST(Energy, PassiveMotionConservesTotalEnergy) {
  test::StateSampler sampler(11);
  const TorqueLaw zero = [](double, const Vec7<double>&, const Vec7<double>&) { return Vec6<double>::Zero().eval(); };
  for (int n = 0; n < 4; ++n) {
    test::RandomState s = sampler.next();
    s.qd *= 0.5;
    const double p = 0.1 * n;
    const double drift = worstRelativeBalance(s, p, zero);
    std::printf("passive state %d payload %.1f kg: worst relative energy drift %.3e\n", n, p, drift);
    EXPECT_LT(drift, 1e-6);
  }
}

TEST(Energy, PowerBalanceWithTorques) {
  test::StateSampler sampler(12);
  // Smooth torques plus joint damping, so the work is neither zero nor one-signed.
  const TorqueLaw law = [](double t, const Vec7<double>&, const Vec7<double>& qd) {
    Vec6<double> u;
    for (int i = 0; i < 6; ++i) u[i] = 8.0 * std::sin(3.0 * t + i) - 2.0 * qd[i];
    return u;
  };
  for (int n = 0; n < 3; ++n) {
    test::RandomState s = sampler.next();
    s.qd *= 0.5;
    const double balance = worstRelativeBalance(s, 0.15 * n, law);
    std::printf("driven state %d: worst relative |dE - W| %.3e\n", n, balance);
    EXPECT_LT(balance, 1e-6);
  }
}

// The rotors are in M (so in T) and nominal joint friction is the only joint torque: T + V falls
// by exactly the friction's work, which is never positive.
TEST(Energy, JointFrictionDissipatesExactlyItsWork) {
  test::StateSampler sampler(13);
  const TorqueLaw friction_only = [](double, const Vec7<double>&, const Vec7<double>& qd) {
    return Vec6<double>(-nominalJointFriction(qd));
  };
  for (int n = 0; n < 2; ++n) {
    test::RandomState s = sampler.next();
    s.qd *= 0.5;
    const double balance = worstRelativeBalance(s, 0.2 * n, friction_only);
    std::printf("friction only, state %d: worst relative |dE - W| %.3e\n", n, balance);
    EXPECT_LT(balance, 1e-6);
    for (int i = 0; i < kNumActuated; ++i) EXPECT_LE(friction_only(0.0, s.q, s.qd)[i] * s.qd[i], 0.0);
  }
}

}  // namespace
}  // namespace biped
