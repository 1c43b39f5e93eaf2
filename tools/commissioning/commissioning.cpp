#include "commissioning/commissioning.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "gait_library.h"

namespace biped::commission {
namespace {

int nearestGait(double kg) {
  int best = 0;
  for (int r = 1; r < gains::kGaitCount; ++r)
    if (std::abs(gains::kGaits[r].nominal_payload_kg - kg) < std::abs(gains::kGaits[best].nominal_payload_kg - kg))
      best = r;
  return best;
}

// One walk with a known load, starting on the controller designed for it; without the supervisor
// unless `supervised` (the calibration walk).
bool recordWalk(const walk::WalkOptions& base, double load_kg, int steps, bool supervised, WalkRecord& record,
                double& walked_s, std::string& error, walk::WalkResult* result = nullptr) {
  walk::WalkOptions o = base;
  o.payload = plant::PayloadSchedule(load_kg);
  o.controller = nearestGait(load_kg);
  o.steps = steps;
  if (!supervised) o.supervisor.mode = SupervisorMode::kOff;
  record = WalkRecord{};
  record.payload_kg = load_kg;
  record.tick_s = 1.0 / o.rate_hz;
  record.latency_ticks = o.robot.sensors.latency_ticks;  // the firmware's setting (walk_session.cpp)
  record.ticks.reserve(static_cast<std::size_t>(steps * 0.8 * o.rate_hz));
  o.on_tick = [&record](const WalkingController::Tick& t, const WalkingController& c) {
    TickRecord r;
    r.time_s = t.estimated.time_s;
    r.stance = c.stance() == kLeftLeg ? 0 : 1;
    r.step = t.step;
    r.q = t.q;
    r.u_motor = t.control.u;
    r.pitch_rate = t.qd[kTorsoPitch];
    record.ticks.push_back(r);
    const TorsoPitchFilter& pitch = c.estimator().pitchFilter();
    record.estimated_pitch = c.estimator().estimatingPitch();
    record.imu_offset_rad = pitch.mountingOffset();
    record.imu_offset_sigma_rad = std::sqrt(pitch.covariance()(TorsoPitchFilter::kOffset, TorsoPitchFilter::kOffset));
  };
  const walk::WalkResult r = walk::runWalk(gains::kGaits, gains::kGaitCount, o);
  if (result) *result = r;
  for (const walk::StepReport& s : r.steps) walked_s += s.duration_s;
  if (r.fell) {
    std::ostringstream m;
    m << "the " << load_kg * 1e3 << " g commissioning walk fell at step " << r.steps_completed << " (" << r.fall_reason
      << "): commissioning needs a robot that walks";
    error = m.str();
    return false;
  }
  return true;
}

}  // namespace

void keepNominalModel(const FitSettings& fit, RobotFileContents& c) {
  for (int st = 0; st < 2; ++st) {
    c.identity.pinned[st] = pinnedMassDistribution();
    c.sigma[st].K.setZero();
    c.sigma[st].first_moment.setZero();
    c.sigma[st].link_inertia.setZero();
    c.sigma[st].mass_kg = 0.0;
  }
  c.torque_constant_scale.fill(1.0);
  c.friction_scale.fill(1.0);
  c.torque_constant_sigma.fill(fit.torque_constant_prior);
  c.friction_sigma.fill(fit.friction_prior);
}

bool setEstimateBias(const std::vector<double>& errors_kg, RobotIdentity& identity, std::string& error) {
  const std::size_t n = errors_kg.size();
  if (n < 10)
    return (error = "the calibration walk gave " + std::to_string(n) + " estimates (need 10: walk longer)"), false;
  double mean = 0.0, var = 0.0;
  for (double e : errors_kg) mean += e / static_cast<double>(n);
  for (double e : errors_kg) var += (e - mean) * (e - mean) / static_cast<double>(n - 1);
  identity.payload_bias_kg = mean;
  // Step-to-step estimates are correlated (the search settles, the filters carry over): count
  // every fourth as independent.
  identity.payload_bias_sigma_kg = std::sqrt(var / (static_cast<double>(n) / 4.0));
  return true;
}

bool setEstimateGain(const std::vector<CommissionResult::Calibration>& c, RobotIdentity& identity, std::string& error) {
  const std::size_t n = c.size();
  if (n < 2) return (error = "a gain needs calibration walks at two loads at least"), false;
  // Least squares of the mean error against the load, weighted by the means' variances.
  double sw = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (const auto& k : c) {
    const double w = 1.0 / std::max(k.sigma_kg * k.sigma_kg, 1e-12);
    sw += w;
    sx += w * k.load_kg;
    sy += w * k.mean_error_kg;
    sxx += w * k.load_kg * k.load_kg;
    sxy += w * k.load_kg * k.mean_error_kg;
  }
  const double det = sw * sxx - sx * sx;
  if (!(det > 1e-12 * sw * sw)) return (error = "the calibration loads must differ"), false;
  const double slope = (sw * sxy - sx * sy) / det;
  identity.payload_bias_kg = (sy - slope * sx) / sw;  // the error at zero load
  identity.payload_gain = 1.0 + slope;
  identity.payload_bias_sigma_kg = std::sqrt(sxx / det);
  identity.payload_gain_sigma = std::sqrt(sw / det);
  return true;
}

int averageWindowsFor(double spread_kg, double target_kg) {
  if (!(target_kg > 0.0) || !(spread_kg > target_kg)) return 1;
  const double n = std::ceil((spread_kg / target_kg) * (spread_kg / target_kg) - 1e-9);
  return static_cast<int>(std::min(n, 8.0));
}

bool commissionRobot(const CommissionSettings& s, CommissionResult& out, std::string& error) {
  out = CommissionResult{};
  if (s.loads_kg.empty()) return (error = "no identification walks"), false;
  const int walks = static_cast<int>(s.loads_kg.size() + s.calibration_kg.size());
  out.walks.resize(s.loads_kg.size());
  for (std::size_t i = 0; i < s.loads_kg.size(); ++i) {
    if (s.progress)
      std::cerr << "commission: walk " << i + 1 << "/" << walks << ", known load " << s.loads_kg[i] * 1e3 << " g, "
                << s.steps << " steps, fixed controller (identification)\n";
    if (!recordWalk(s.walk, s.loads_kg[i], s.steps, false, out.walks[i], out.walked_s, error)) return false;
  }
  if (!fitRobot(out.walks, s.fit, out.fit, error)) return false;
  RobotFileContents& c = out.fit.contents;
  // The fit's bodies and actuators are reported, not used: the nominal model, unidentified.
  if (!s.identified_model) keepNominalModel(s.fit, c);
  // The calibration: the supervisor, against the identified robot, carrying known loads. What its
  // estimate still misses is the payload-equivalent of the robot's remaining error at the hand.
  // Each walk runs with the correction found by the walks before it (the first with none), so that
  // the estimators' range covers what this robot reads and the controller in the loop is the
  // load's; what the uncorrected estimate reads is then bias + gain x p_hat. With more than one
  // pass, the later passes walk every load again with the previous pass's fit, and the file takes
  // the last pass's.
  if (s.calibration_kg.empty()) return (error = "no calibration load"), false;
  std::vector<double> loads = s.calibration_kg;
  std::sort(loads.begin(), loads.end());
  const int passes = s.calibration_passes > 0 ? s.calibration_passes : (loads.size() > 1 ? 2 : 1);
  const int total = static_cast<int>(s.loads_kg.size() + static_cast<std::size_t>(passes) * loads.size());
  int walk_index = static_cast<int>(s.loads_kg.size());
  double bias = 0.0, gain = 1.0;
  std::vector<double> spreads;
  for (int pass = 0; pass < passes; ++pass) {
    out.calibrations.clear();
    out.calibration_errors_kg.clear();
    spreads.clear();
    for (double load : loads) {
      ++walk_index;
      if (s.progress)
        std::cerr << "commission: walk " << walk_index << "/" << total << ", known load " << load * 1e3 << " g, "
                  << s.steps << " steps, supervisor " << supervisorModeName(s.walk.supervisor.mode) << " (calibration"
                  << (passes > 1 ? ", pass " + std::to_string(pass + 1) : std::string()) << ")\n";
      walk::WalkOptions calibration = s.walk;
      RobotIdentity used = c.identity;
      used.payload_bias_kg = bias;
      used.payload_gain = gain;
      used.estimate_average_windows = 1;
      calibration.robot_identity = &used;
      WalkRecord record;
      walk::WalkResult result;
      if (!recordWalk(calibration, load, s.steps, true, record, out.walked_s, error, &result)) return false;
      std::vector<double> errors;
      for (const walk::StepReport& step : result.steps)
        if (step.k >= s.first_scored_step && step.p_hat_kg >= 0.0) errors.push_back(bias + gain * step.p_hat_kg - load);
      RobotIdentity one;
      if (!setEstimateBias(errors, one, error)) return false;
      double spread = 0.0;
      for (double e : errors) spread += (e - one.payload_bias_kg) * (e - one.payload_bias_kg);
      spread = std::sqrt(spread / static_cast<double>(errors.size() - 1));
      out.calibrations.push_back({load, one.payload_bias_kg, one.payload_bias_sigma_kg, spread});
      out.calibration_errors_kg.insert(out.calibration_errors_kg.end(), errors.begin(), errors.end());
      spreads.push_back(spread);
      if (pass == 0 && bias == 0.0) bias = one.payload_bias_kg;  // the first walk's, for the next walks
    }
    if (loads.size() == 1) {
      if (!setEstimateBias(out.calibration_errors_kg, c.identity, error)) return false;
    } else if (!setEstimateGain(out.calibrations, c.identity, error)) {
      return false;
    }
    bias = c.identity.payload_bias_kg;
    gain = c.identity.payload_gain;
    std::string bounds;
    if (pass + 1 < passes && !checkPhysicalBounds(c, bounds))
      return (error = "calibration pass " + std::to_string(pass + 1) + ": " + bounds), false;
  }
  double spread2 = 0.0;
  for (double v : spreads) spread2 += v * v / static_cast<double>(spreads.size());
  c.identity.estimate_average_windows =
      s.average_windows > 0 ? s.average_windows : averageWindowsFor(std::sqrt(spread2), s.average_target_kg);
  std::ostringstream procedure;
  procedure << "tools/commission: identification walk(s) of " << s.steps << " steps with known loads";
  for (double l : s.loads_kg) procedure << " " << l * 1e3;
  procedure << " g (fixed controller), then " << s.steps << " steps carrying";
  for (std::size_t i = 0; i < loads.size(); ++i) procedure << (i ? ", " : " ") << loads[i] * 1e3;
  procedure << " g (supervisor " << supervisorModeName(s.walk.supervisor.mode) << ")";
  if (passes > 1) procedure << " in " << passes << " passes";
  if (c.identity.estimate_average_windows != 1)
    procedure << ", decisions on the mean of " << c.identity.estimate_average_windows << " settled windows";
  procedure << "; " << out.walked_s << " s walked; model " << (s.identified_model ? "identified" : "nominal");
  c.procedure = procedure.str();
  return true;
}

}  // namespace biped::commission
