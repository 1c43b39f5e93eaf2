// hzd-design: designs one gait of the library (see --help).
#include <cstdio>
#include <iostream>

#include "common/cli_args.h"
#include "hzd/closed_loop_check.h"
#include "hzd/gait_design.h"

int main(int argc, char** argv) {
  using namespace biped;
  cli::Args args({{"payload-kg", true, "nominal payload of this controller", "KG"},
                  {"degree", true, "Bezier degree (default 5)", "M"},
                  {"help", false, "show this help", ""}});
  if (!args.parse(argc, argv)) {
    std::cerr << "hzd-design: " << args.error() << "\n";
    return cli::kExitUsage;
  }
  hzd::DesignSettings cfg;
  double degree = 5;
  if (!args.number("payload-kg", 0.0, cfg.payload_kg) || !args.number("degree", 5, degree)) {
    std::cerr << "hzd-design: " << args.error() << "\n";
    return cli::kExitUsage;
  }
  cfg.degree = static_cast<int>(degree);
  const std::vector<double> x0 = hzd::defaultInitialGuess(cfg.degree);
  const hzd::DesignResult r0 = hzd::evaluateDesign(cfg, x0);
  std::cerr << "initial: cost " << r0.orbit.cost_u2 << " violation " << r0.max_violation << " mult " << r0.orbit.multiplier
            << " speed " << r0.orbit.speed << " zeta- " << r0.orbit.zeta_minus << "\n";
  const hzd::DesignResult r = hzd::designGait(cfg, x0, &std::cerr);
  std::cerr << "seconds " << r.seconds << " feasible " << r.feasible << "\n";
  const biped::GaitParameters gait = hzd::makeGaitParameters(r.orbit, cfg.payload_kg, hzd::FeedbackGains{});
  const hzd::ClosedLoopCheck c = hzd::checkClosedLoop(gait, Eigen::Map<const hzd::PostImpactState>(gait.fixed_point), cfg.payload_kg);
  std::cerr << "closed loop ok " << c.ok << " " << c.failure << " iters " << c.iterations << " resid " << c.fixed_point_residual
            << " radius " << c.spectral_radius << " T " << c.step.duration_s << " (design " << r.orbit.duration << ") L "
            << c.step.length_m << " (design " << r.orbit.shape.step_length << ") E " << c.step.energy_J << "\n";
  for (auto e : c.eigenvalues) std::cerr << std::abs(e) << " ";
  std::cerr << "\n";
  for (double v : r.x) std::printf("%.6f ", v);
  std::printf("\n");
  return 0;
}
