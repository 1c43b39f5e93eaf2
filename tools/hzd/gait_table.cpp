#include "hzd/gait_table.h"

#include <algorithm>
#include <map>

#include "common/json_read.h"
#include "common/json_writer.h"

namespace biped::hzd {

GaitTable makeGaitTable(const DesignSettings& settings, const DesignResult& design, FeedbackGains gains,
                        const ClosedLoopCheck& check) {
  GaitTable t;
  t.settings = settings;
  t.gains = gains;
  t.design_variables = design.x;
  t.gait = makeGaitParameters(design.orbit, settings.payload_kg, gains);
  if (check.ok) {  // the closed loop's own fixed point (equal to the design's up to integration error)
    for (int i = 0; i < 2 * kNumCoords; ++i) t.gait.fixed_point[i] = check.fixed_point[i];
  }
  t.feasible = design.feasible;
  t.max_violation = design.max_violation;
  t.restricted_multiplier = design.orbit.multiplier;
  t.step_duration_s = design.orbit.duration;
  t.step_length_m = design.orbit.shape.step_length;
  t.speed_mps = design.orbit.speed;
  t.u2_per_step = design.orbit.cost_u2;
  t.u2_per_meter = design.orbit.cost_u2 / design.orbit.shape.step_length;
  t.closed_loop_ok = check.ok;
  t.closed_loop_failure = check.failure;
  t.spectral_radius = check.spectral_radius;
  for (const auto& e : check.eigenvalues) t.eigenvalue_magnitudes.push_back(std::abs(e));
  t.fixed_point_residual = check.fixed_point_residual;
  t.closed_loop_step = check.step;
  t.energy_per_step_J = check.step.energy_J;
  const double weight = (pinnedMassDistribution().mass_kg + settings.payload_kg) * params::kGravity;
  t.cost_of_transport = check.step.length_m > 0 ? check.step.energy_J / (weight * check.step.length_m) : 0.0;
  std::map<int, double> margin;
  for (std::size_t i = 0; i < design.constraints.g.size(); ++i) {
    const int k = static_cast<int>(design.constraints.kind[i]);
    const double m = -design.constraints.g[i];
    margin[k] = margin.count(k) ? std::min(margin[k], m) : m;
  }
  for (const auto& [k, m] : margin) t.margins.emplace_back(constraintName(static_cast<ConstraintKind>(k)), m);
  return t;
}

namespace {

std::vector<double> row(const double* v, int n) { return std::vector<double>(v, v + n); }

// Extremes over the designed orbit, in physical units.
void writeOrbitExtremes(std::ostream& o, const DesignResult& d) {
  double min_fz = 1e300, max_ratio = 0, max_leg = 0, max_arm = 0, min_knee = 1e300, min_clear = 1e300;
  const int n = static_cast<int>(d.orbit.samples.size());
  for (int j = 0; j < n; ++j) {
    const auto& s = d.orbit.samples[j];
    min_fz = std::min(min_fz, s.ground_reaction[1]);
    max_ratio = std::max(max_ratio, std::abs(s.ground_reaction[0]) / s.ground_reaction[1]);
    max_leg = std::max(max_leg, s.u.head<4>().cwiseAbs().maxCoeff());
    max_arm = std::max(max_arm, s.u.tail<2>().cwiseAbs().maxCoeff());
    min_knee = std::min({min_knee, s.q[kStanceKnee], s.q[kSwingKnee]});
    if (std::abs(s.s - 0.5) < 1e-9) min_clear = s.swing_toe[1];
  }
  o << "  \"orbit_extremes\": {\"min_normal_force_N\": " << json::number(min_fz)
    << ", \"max_friction_ratio\": " << json::number(max_ratio)
    << ", \"max_abs_leg_torque_Nm\": " << json::number(max_leg)
    << ", \"max_abs_arm_torque_Nm\": " << json::number(max_arm) << ", \"min_knee_rad\": " << json::number(min_knee)
    << ", \"mid_step_swing_clearance_m\": " << json::number(min_clear) << ", \"old_stance_liftoff_mps\": "
    << json::number(d.orbit.shape.impact.old_stance_toe_velocity[1] * d.orbit.theta_rate_minus)
    << ", \"impact_friction_ratio\": " << json::number(d.orbit.shape.impact.friction_ratio) << "},\n";
}

}  // namespace

void writeGaitTable(std::ostream& o, const GaitTable& t) {
  const GaitParameters& g = t.gait;
  const DesignSettings& s = t.settings;
  o << "{\n";
  o << "  \"format\": \"biped-gait-table/1\",\n";
  o << "  \"nominal_payload_kg\": " << json::number(g.nominal_payload_kg) << ",\n";
  o << "  \"feasible\": " << (t.feasible ? "true" : "false") << ",\n";
  o << "  \"closed_loop_ok\": " << (t.closed_loop_ok ? "true" : "false") << ",\n";
  if (!t.closed_loop_failure.empty())
    o << "  \"closed_loop_failure\": " << json::quoted(t.closed_loop_failure) << ",\n";
  o << "  \"bezier_degree\": " << g.degree << ",\n";
  o << "  \"bezier_coefficients\": {\n";
  const char* names[kNumActuated] = {"stance_hip", "stance_knee", "swing_hip", "swing_knee", "shoulder", "elbow"};
  for (int i = 0; i < kNumActuated; ++i)
    o << "    " << json::quoted(names[i]) << ": " << json::array(row(g.alpha[i], g.degree + 1))
      << (i + 1 < kNumActuated ? ",\n" : "\n");
  o << "  },\n";
  o << "  \"theta_plus_rad\": " << json::number(g.theta_plus) << ",\n";
  o << "  \"theta_minus_rad\": " << json::number(g.theta_minus) << ",\n";
  o << "  \"feedback_gains\": {\"kp\": " << json::number(g.kp) << ", \"kd\": " << json::number(g.kd) << "},\n";
  o << "  \"fixed_point_post_impact\": {\"q\": " << json::array(row(g.fixed_point, kNumCoords))
    << ", \"qd\": " << json::array(row(g.fixed_point + kNumCoords, kNumCoords)) << "},\n";
  o << "  \"step_duration_s\": " << json::number(t.step_duration_s) << ",\n";
  o << "  \"step_length_m\": " << json::number(t.step_length_m) << ",\n";
  o << "  \"speed_mps\": " << json::number(t.speed_mps) << ",\n";
  o << "  \"energy_per_step_J\": " << json::number(t.energy_per_step_J) << ",\n";
  o << "  \"cost_of_transport\": " << json::number(t.cost_of_transport) << ",\n";
  o << "  \"u2_per_step_N2m2s\": " << json::number(t.u2_per_step) << ",\n";
  o << "  \"design_cost_u2_per_m\": " << json::number(t.u2_per_meter) << ",\n";
  o << "  \"poincare\": {\"restricted_multiplier\": " << json::number(t.restricted_multiplier)
    << ", \"full_order_spectral_radius\": " << json::number(t.spectral_radius)
    << ", \"full_order_eigenvalue_magnitudes\": " << json::array(t.eigenvalue_magnitudes)
    << ", \"fixed_point_residual\": " << json::number(t.fixed_point_residual) << "},\n";
  o << "  \"closed_loop_step\": {\"duration_s\": " << json::number(t.closed_loop_step.duration_s)
    << ", \"length_m\": " << json::number(t.closed_loop_step.length_m)
    << ", \"energy_J\": " << json::number(t.closed_loop_step.energy_J)
    << ", \"min_normal_force_N\": " << json::number(t.closed_loop_step.min_normal_force_N)
    << ", \"max_friction_ratio\": " << json::number(t.closed_loop_step.max_friction_ratio)
    << ", \"max_abs_torque_Nm\": " << json::number(t.closed_loop_step.max_abs_torque_Nm)
    << ", \"min_swing_clearance_m\": " << json::number(t.closed_loop_step.min_swing_clearance_m) << "},\n";
  writeOrbitExtremes(o, evaluateDesign(s, t.design_variables));
  o << "  \"constraint_margins\": {";
  for (std::size_t i = 0; i < t.margins.size(); ++i)
    o << (i ? ", " : "") << json::quoted(t.margins[i].first) << ": " << json::number(t.margins[i].second);
  o << "},\n";
  o << "  \"max_constraint_violation\": " << json::number(t.max_violation) << ",\n";
  o << "  \"design_variables\": " << json::array(t.design_variables) << ",\n";
  o << "  \"initial_design_variables\": " << json::array(t.initial_design_variables) << ",\n";
  o << "  \"tool\": {\"name\": \"hzd-design\", \"source_revision\": " << json::quoted(t.source_revision)
    << ", \"warm_start\": " << json::quoted(t.warm_start) << ", \"options\": {"
    << "\"degree\": " << s.degree << ", \"intervals\": " << s.intervals
    << ", \"min_normal_force_N\": " << json::number(s.min_normal_force_N)
    << ", \"max_friction_ratio\": " << json::number(s.max_friction_ratio)
    << ", \"swing_clearance_m\": " << json::number(s.swing_clearance_m)
    << ", \"min_speed_mps\": " << json::number(s.min_speed_mps)
    << ", \"max_speed_mps\": " << json::number(s.max_speed_mps)
    << ", \"max_restricted_multiplier\": " << json::number(s.max_restricted_multiplier)
    << ", \"min_liftoff_speed_mps\": " << json::number(s.min_liftoff_speed_mps)
    << ", \"min_touchdown_speed_mps\": " << json::number(s.min_touchdown_speed_mps)
    << ", \"min_theta_rate\": " << json::number(s.min_theta_rate)
    << ", \"torque_reference_Nm\": " << json::number(s.torque_reference_Nm)
    << ", \"rotor_scale\": " << json::number(s.rotor_scale) << ", \"max_outer_iterations\": " << s.max_outer_iterations
    << ", \"max_inner_iterations\": " << s.max_inner_iterations
    << ", \"constraint_tolerance\": " << json::number(s.constraint_tolerance);
  // Written only when not the default, so that the tables designed before it are unchanged.
  if (s.cost_tolerance != DesignSettings{}.cost_tolerance)
    o << ", \"cost_tolerance\": " << json::number(s.cost_tolerance);
  o << "}}\n";
  o << "}\n";
}

namespace {

bool readTable(const std::string& path, const nlohmann::json& v, GaitTable& t, std::string& error) {
  const std::string format = v.value("format", "");
  if (format != "biped-gait-table/1") {
    error = path + ": not a gait table (format '" + format + "')";
    return false;
  }
  t = GaitTable{};
  GaitParameters& g = t.gait;
  g.nominal_payload_kg = v.at("nominal_payload_kg").get<double>();
  g.degree = v.at("bezier_degree").get<int>();
  if (g.degree < 1 || g.degree > kMaxBezierDegree) {
    error = path + ": bad bezier_degree";
    return false;
  }
  const char* names[kNumActuated] = {"stance_hip", "stance_knee", "swing_hip", "swing_knee", "shoulder", "elbow"};
  for (int i = 0; i < kNumActuated; ++i) {
    const std::vector<double> a = v.at("bezier_coefficients").at(names[i]).get<std::vector<double>>();
    if (static_cast<int>(a.size()) != g.degree + 1) {
      error = path + ": bezier_coefficients." + names[i] + " has the wrong length";
      return false;
    }
    std::copy(a.begin(), a.end(), g.alpha[i]);
  }
  g.theta_plus = v.at("theta_plus_rad").get<double>();
  g.theta_minus = v.at("theta_minus_rad").get<double>();
  g.kp = v.at("feedback_gains").at("kp").get<double>();
  g.kd = v.at("feedback_gains").at("kd").get<double>();
  g.step_duration_s = v.at("step_duration_s").get<double>();
  const std::vector<double> fq = v.at("fixed_point_post_impact").at("q").get<std::vector<double>>(),
                            fqd = v.at("fixed_point_post_impact").at("qd").get<std::vector<double>>();
  if (fq.size() != kNumCoords || fqd.size() != kNumCoords) {
    error = path + ": fixed_point_post_impact needs 7 + 7 numbers";
    return false;
  }
  std::copy(fq.begin(), fq.end(), g.fixed_point);
  std::copy(fqd.begin(), fqd.end(), g.fixed_point + kNumCoords);
  t.gains = FeedbackGains{g.kp, g.kd};
  t.settings.payload_kg = g.nominal_payload_kg;
  t.settings.degree = g.degree;
  const nlohmann::json& opt = v.at("tool").at("options");
  t.settings.intervals = opt.at("intervals").get<int>();
  t.settings.min_normal_force_N = opt.at("min_normal_force_N").get<double>();
  t.settings.max_friction_ratio = opt.at("max_friction_ratio").get<double>();
  t.settings.swing_clearance_m = opt.at("swing_clearance_m").get<double>();
  t.settings.min_speed_mps = opt.at("min_speed_mps").get<double>();
  t.settings.max_speed_mps = opt.at("max_speed_mps").get<double>();
  t.settings.max_restricted_multiplier = opt.at("max_restricted_multiplier").get<double>();
  t.settings.min_liftoff_speed_mps = opt.at("min_liftoff_speed_mps").get<double>();
  // Recorded since the actuators joined the model; older tables used today's defaults.
  const DesignSettings defaults;
  auto optional = [&opt](const char* key, double fallback) { return opt.value(key, fallback); };
  t.settings.min_touchdown_speed_mps = optional("min_touchdown_speed_mps", defaults.min_touchdown_speed_mps);
  t.settings.min_theta_rate = optional("min_theta_rate", defaults.min_theta_rate);
  t.settings.torque_reference_Nm = optional("torque_reference_Nm", defaults.torque_reference_Nm);
  t.settings.rotor_scale = optional("rotor_scale", 0.0);  // tables without it were designed without rotors
  t.settings.max_outer_iterations = opt.at("max_outer_iterations").get<int>();
  t.settings.max_inner_iterations = opt.at("max_inner_iterations").get<int>();
  t.settings.constraint_tolerance = opt.at("constraint_tolerance").get<double>();
  t.settings.cost_tolerance = optional("cost_tolerance", defaults.cost_tolerance);
  if (t.settings.intervals < 2) {
    error = path + ": tool.options.intervals missing or too small";
    return false;
  }
  t.design_variables = v.at("design_variables").get<std::vector<double>>();
  t.initial_design_variables = v.at("initial_design_variables").get<std::vector<double>>();
  t.feasible = v.at("feasible").get<bool>();
  t.closed_loop_ok = v.at("closed_loop_ok").get<bool>();
  t.restricted_multiplier = v.at("poincare").at("restricted_multiplier").get<double>();
  t.spectral_radius = v.at("poincare").at("full_order_spectral_radius").get<double>();
  t.step_duration_s = g.step_duration_s;
  t.step_length_m = v.at("step_length_m").get<double>();
  t.speed_mps = v.at("speed_mps").get<double>();
  t.energy_per_step_J = v.at("energy_per_step_J").get<double>();
  t.cost_of_transport = v.at("cost_of_transport").get<double>();
  t.u2_per_meter = v.at("design_cost_u2_per_m").get<double>();
  t.source_revision = v.at("tool").at("source_revision").get<std::string>();
  t.warm_start = v.at("tool").at("warm_start").get<std::string>();
  if (static_cast<int>(t.design_variables.size()) != numDesignVariables(g.degree)) {
    error = path + ": design_variables has the wrong length for degree " + std::to_string(g.degree);
    return false;
  }
  return true;
}

}  // namespace

bool readGaitTable(const std::string& path, GaitTable& t, std::string& error) {
  nlohmann::json v;
  if (!json::readFile(path, v, error)) return false;
  try {
    return readTable(path, v, t, error);
  } catch (const nlohmann::json::exception& e) {  // a missing key or a value of the wrong type
    error = path + ": " + e.what();
    return false;
  }
}

}  // namespace biped::hzd
