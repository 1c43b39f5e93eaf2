#include "hzd/gait_design.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace biped::hzd {
namespace {

constexpr int kStride = 12;

// Simpson weights over the 2N+1 samples, in units of the interval width h.
std::vector<double> simpsonWeights(int n) {
  std::vector<double> w(n, 0.0);
  for (int k = 0; k + 2 < n; k += 2) {
    w[k] += 1.0 / 6.0;
    w[k + 1] += 4.0 / 6.0;
    w[k + 2] += 1.0 / 6.0;
  }
  return w;
}

struct GaitResidual {
  const DesignSettings* cfg;
  const std::vector<double>* lambda;
  double mu;
  int num_samples;
  int num_constraints;
  std::vector<double> weights;

  template <typename T>
  bool operator()(T const* const* params, T* residuals) const {
    using std::sqrt;
    const OrbitEvaluation<T> ev = evaluateOrbit<T>(params[0], *cfg);
    const T h = (ev.shape.theta_minus - ev.shape.theta_plus) / T(static_cast<double>(cfg->intervals));
    const T length = ev.shape.step_length > T(0.05) ? ev.shape.step_length : T(0.05);
    int r = 0;
    for (int j = 0; j < num_samples; ++j) {
      const T scale = sqrt(T(weights[j]) * h / (ev.samples[j].dtheta * length)) / T(cfg->torque_reference_Nm);
      for (int i = 0; i < kNumActuated; ++i) residuals[r++] = ev.samples[j].u[i] * scale;
    }
    const ConstraintValues<T> c = evaluateConstraints<T>(ev, *cfg);
    if (static_cast<int>(c.g.size()) != num_constraints) return false;
    const T root_mu(std::sqrt(mu));
    for (int i = 0; i < num_constraints; ++i) {
      const T shifted = c.g[i] + T((*lambda)[i] / mu);
      residuals[r++] = shifted > T(0.0) ? root_mu * shifted : T(0.0);
    }
    return true;
  }
};

void fillConstraintReport(DesignResult& r, const DesignSettings& cfg) {
  r.orbit = evaluateOrbit<double>(r.x.data(), cfg);
  r.constraints = evaluateConstraints<double>(r.orbit, cfg);
  r.max_violation = 0.0;
  for (double g : r.constraints.g) r.max_violation = std::max(r.max_violation, g);
  r.feasible = r.max_violation <= cfg.constraint_tolerance && std::isfinite(r.orbit.cost_u2);
}

void setBounds(ceres::Problem& problem, double* x, int degree) {
  const double lower[kImpactVariables] = {0.05, 0.0, 0.0, -0.5, params::kShoulderMin_rad, params::kElbowMin_rad};
  const double upper[kImpactVariables] = {0.6, 1.2, 1.2, 0.5, params::kShoulderMax_rad, params::kElbowMax_rad};
  for (int i = 0; i < kImpactVariables; ++i) {
    problem.SetParameterLowerBound(x, i, lower[i]);
    problem.SetParameterUpperBound(x, i, upper[i]);
  }
  for (int i = kImpactVariables; i < numDesignVariables(degree); ++i) {
    problem.SetParameterLowerBound(x, i, -3.0);
    problem.SetParameterUpperBound(x, i, 3.0);
  }
}

}  // namespace

std::vector<double> defaultInitialGuess(int degree) {
  std::vector<double> x(numDesignVariables(degree), 0.0);
  x[kThetaMinus] = 0.2;
  x[kStanceKneeMinus] = 0.15;
  x[kSwingKneeMinus] = 0.15;
  x[kTorsoMinus] = 0.1;
  x[kShoulderMinus] = -0.6;
  x[kElbowMinus] = -1.0;
  const GaitShape<double> g = buildShape<double>(x.data(), degree, 0.0, 1.0);
  for (int k = 2; k < degree; ++k) {
    const double f = static_cast<double>(k) / degree;
    for (int i = 0; i < kNumActuated; ++i) {
      const double start = g.impact.q_post[i];
      x[alphaIndex(k, i)] = start + f * (g.q_minus[i] - start);
    }
    x[alphaIndex(k, kSwingKnee)] += 0.8 * std::sin(M_PI * f);
  }
  return x;
}

std::vector<double> convertDegree(const std::vector<double>& x, int from_degree, int to_degree) {
  if (from_degree == to_degree) return x;
  // Sample the old curves at the new control points' Greville abscissae; keep the impact.
  const GaitShape<double> g = buildShape<double>(x.data(), from_degree, 0.0, 1.0);
  std::vector<double> y(numDesignVariables(to_degree), 0.0);
  std::copy(x.begin(), x.begin() + kImpactVariables, y.begin());
  for (int k = 2; k < to_degree; ++k) {
    const double s = static_cast<double>(k) / to_degree;
    for (int i = 0; i < kNumActuated; ++i) y[alphaIndex(k, i)] = bezier<double>(g.alpha[i], from_degree, s).value;
  }
  return y;
}

DesignResult evaluateDesign(const DesignSettings& settings, const std::vector<double>& x) {
  DesignResult r;
  r.x = x;
  fillConstraintReport(r, settings);
  return r;
}

DesignResult designGait(const DesignSettings& settings, const std::vector<double>& x0, std::ostream* progress) {
  const auto start = std::chrono::steady_clock::now();
  DesignResult result;
  result.x = x0;
  const int n = 2 * settings.intervals + 1;
  const int num_constraints =
      static_cast<int>(evaluateConstraints<double>(evaluateOrbit<double>(x0.data(), settings), settings).g.size());
  std::vector<double> lambda(num_constraints, 0.0);
  double mu = 10.0;
  double previous_violation = 1e300;
  double previous_cost = 1e300;

  for (int outer = 1; outer <= settings.max_outer_iterations; ++outer) {
    ceres::Problem::Options problem_options;
    ceres::Problem problem(problem_options);
    auto* functor = new GaitResidual{&settings, &lambda, mu, n, num_constraints, simpsonWeights(n)};
    auto* cost_function = new ceres::DynamicAutoDiffCostFunction<GaitResidual, kStride>(functor);
    cost_function->AddParameterBlock(static_cast<int>(result.x.size()));
    cost_function->SetNumResiduals(6 * n + num_constraints);
    problem.AddResidualBlock(cost_function, nullptr, result.x.data());
    setBounds(problem, result.x.data(), settings.degree);

    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.max_num_iterations = settings.max_inner_iterations;
    options.function_tolerance = 1e-12;
    options.gradient_tolerance = 1e-12;
    options.parameter_tolerance = 1e-12;
    options.num_threads = 1;  // deterministic
    options.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    result.ceres_iterations += static_cast<int>(summary.iterations.size());
    result.outer_iterations = outer;

    fillConstraintReport(result, settings);
    for (int i = 0; i < num_constraints; ++i) lambda[i] = std::max(0.0, lambda[i] + mu * result.constraints.g[i]);
    if (progress) {
      *progress << "  outer " << outer << ": mu " << mu << ", cost "
                << result.orbit.cost_u2 / result.orbit.shape.step_length << " N^2 m^2 s / m, max violation "
                << result.max_violation << ", multiplier " << result.orbit.multiplier << ", speed "
                << result.orbit.speed << " m/s, " << summary.iterations.size() << " LM iterations ("
                << ceres::TerminationTypeToString(summary.termination_type) << ")\n";
    }
    if (result.max_violation > 0.25 * previous_violation) mu = std::min(mu * 5.0, 1e6);
    const double cost = result.orbit.cost_u2 / result.orbit.shape.step_length;
    const bool converged =
        result.feasible && outer >= 3 && std::abs(cost - previous_cost) <= settings.cost_tolerance * std::abs(cost);
    previous_violation = result.max_violation;
    previous_cost = cost;
    if (converged) break;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace biped::hzd
