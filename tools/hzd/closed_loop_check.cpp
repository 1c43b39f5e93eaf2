#include "hzd/closed_loop_check.h"

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "control/hzd_control_law.h"

namespace biped::hzd {

GaitParameters makeGaitParameters(const OrbitEvaluation<double>& orbit, double payload_kg, FeedbackGains gains) {
  GaitParameters g{};
  const GaitShape<double>& s = orbit.shape;
  g.nominal_payload_kg = payload_kg;
  g.degree = s.degree;
  for (int i = 0; i < kNumActuated; ++i)
    for (int k = 0; k <= s.degree; ++k) g.alpha[i][k] = s.alpha[i][k];
  g.theta_plus = s.theta_plus;
  g.theta_minus = s.theta_minus;
  g.kp = gains.kp;
  g.kd = gains.kd;
  g.step_duration_s = orbit.duration;
  for (int i = 0; i < kNumCoords; ++i) {
    g.fixed_point[i] = s.impact.q_post[i];
    g.fixed_point[kNumCoords + i] = s.impact.qd_post[i] * orbit.theta_rate_minus;
  }
  return g;
}

bool poincareMap(const GaitParameters& gait, const PostImpactState& x, double payload_kg, double plant_dt,
                 PostImpactState& next, plant::StepRecord* record, std::string* failure) {
  plant::ReferencePlantOptions options;
  options.dt_s = plant_dt;
  plant::ReferencePlant plant(options, plant::PayloadSchedule(payload_kg));
  plant.reset(x.head<kNumCoords>(), x.tail<kNumCoords>());
  const plant::ModelTorqueLaw law = [&gait](const Vec7<double>& q, const Vec7<double>& qd) {
    return hzdControl(gait, q, qd).u;
  };
  while (plant.stepsCompleted() == 0 && !plant.failure().failed) plant.advance(law, 0.05);
  if (plant.failure().failed) {
    if (failure) *failure = plant.failure().reason;
    return false;
  }
  const plant::StepRecord& r = plant.steps().front();
  next.head<kNumCoords>() = r.q_post;
  next.tail<kNumCoords>() = r.qd_post;
  if (record) *record = r;
  return true;
}

ClosedLoopCheck checkClosedLoop(const GaitParameters& gait, const PostImpactState& start, double payload_kg,
                                double plant_dt) {
  ClosedLoopCheck c;
  PostImpactState x = start, next;
  for (c.iterations = 1; c.iterations <= 60; ++c.iterations) {
    if (!poincareMap(gait, x, payload_kg, plant_dt, next, &c.step, &c.failure)) return c;
    c.fixed_point_residual = (next - x).norm();
    x = next;
    if (c.fixed_point_residual < 1e-11) break;
  }
  c.fixed_point = x;
  Eigen::Matrix<double, 2 * kNumCoords, 2 * kNumCoords> jac;
  const double eps = 1e-6;
  for (int i = 0; i < 2 * kNumCoords; ++i) {
    PostImpactState plus = x, minus = x, p_plus, p_minus;
    plus[i] += eps;
    minus[i] -= eps;
    if (!poincareMap(gait, plus, payload_kg, plant_dt, p_plus, nullptr, &c.failure) ||
        !poincareMap(gait, minus, payload_kg, plant_dt, p_minus, nullptr, &c.failure)) {
      c.failure = "perturbed step failed: " + c.failure;
      return c;
    }
    jac.col(i) = (p_plus - p_minus) / (2 * eps);
  }
  const Eigen::EigenSolver<decltype(jac)> eig(jac, false);
  for (int i = 0; i < 2 * kNumCoords; ++i) c.eigenvalues.push_back(eig.eigenvalues()[i]);
  std::sort(c.eigenvalues.begin(), c.eigenvalues.end(),
            [](const std::complex<double>& a, const std::complex<double>& b) { return std::abs(a) > std::abs(b); });
  c.spectral_radius = std::abs(c.eigenvalues.front());
  c.ok = c.spectral_radius < 1.0 && c.fixed_point_residual < 1e-8;
  if (!c.ok && c.failure.empty()) c.failure = "closed loop not exponentially stable or fixed point not reached";
  return c;
}

}  // namespace biped::hzd
