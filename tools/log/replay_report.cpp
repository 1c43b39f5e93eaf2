#include "log/replay_report.h"

#include <cstdio>

namespace biped::replay {

namespace {

std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (std::size_t i = 1; i < words.size(); ++i) s += (i > 1 ? " " : "") + words[i];
  return s;
}

std::string divergenceText(const Divergence& d) {
  char head[200];
  std::snprintf(head, sizeof head, "tick %lld (step %d, sensor time %.6f s): %s seq %lld, field %s",
                static_cast<long long>(d.tick), d.step, d.sensor_time_s, d.message.c_str(),
                static_cast<long long>(d.seq), d.diff.field.c_str());
  return std::string(head) + ": recorded " + d.diff.recorded + ", replayed " + d.diff.replayed;
}

// What a per-step table calls a different decision: estimate, candidates, signals or controller
// (not the supervisor mode field, which a counterfactual replay changes on purpose).
std::string decisionDifference(const biped_lcm::step_decision_t* a, const biped_lcm::step_decision_t* b) {
  if (a == nullptr || b == nullptr) return a == nullptr ? "not recorded" : "not replayed";
  std::string s;
  auto add = [&s](bool differs, const char* what) {
    if (differs) s += (s.empty() ? "" : ", ") + std::string(what);
  };
  add(a->p_hat_kg != b->p_hat_kg, "p_hat");
  bool cands = a->candidate_count != b->candidate_count, signals = false;
  for (int k = 0; k < 9; ++k) {
    cands = cands || a->candidates_kg[k] != b->candidates_kg[k];
    signals = signals || a->monitoring[k] != b->monitoring[k];
  }
  add(cands, "candidates");
  add(signals, "monitoring");
  add(a->chosen_controller != b->chosen_controller || a->previous_controller != b->previous_controller, "controller");
  add(a->step != b->step || a->sensor_time_s != b->sensor_time_s, "step timing");
  return s;
}

const biped_lcm::step_decision_t* at(const std::vector<biped_lcm::step_decision_t>& v, std::size_t i) {
  return i < v.size() ? &v[i] : nullptr;
}

void printStepTable(std::ostream& o, const RecordedRun& run, const ReplayReport& r) {
  o << "step | recorded:   p_hat g  cands best g ctrl -> next | replayed:   p_hat g  cands best g ctrl -> next | what "
       "differs\n";
  const std::size_t n = std::max(run.decisions.size(), r.replayed_decisions.size());
  auto cell = [](const biped_lcm::step_decision_t* d) {
    char buf[80];
    if (d == nullptr)
      std::snprintf(buf, sizeof buf, "%36s", "-");
    else
      std::snprintf(buf, sizeof buf, "%16.1f %6d %6.0f %4d -> %4d", d->p_hat_kg * 1e3, d->candidate_count,
                    d->candidates_kg[0] * 1e3, d->previous_controller, d->chosen_controller);
    return std::string(buf);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const auto* a = at(run.decisions, i);
    const auto* b = at(r.replayed_decisions, i);
    const std::string differs = decisionDifference(a, b);
    char step[16];
    const int index = a != nullptr ? a->step : (b != nullptr ? b->step : -1);
    std::snprintf(step, sizeof step, "%4d", index);
    o << step << " | " << cell(a) << " | " << cell(b) << " | " << differs << "\n";
  }
}

nlohmann::json decisionJson(const biped_lcm::step_decision_t& d) {
  return {{"step", d.step},
          {"sensor_time_s", d.sensor_time_s},
          {"p_hat_kg", d.p_hat_kg},
          {"candidate_count", d.candidate_count},
          {"best_candidate_kg", d.candidates_kg[0]},
          {"previous_controller", d.previous_controller},
          {"chosen_controller", d.chosen_controller},
          {"gait_speed_mps", d.gait_speed_mps},
          {"commanded_speed_mps", d.commanded_speed_mps}};
}

nlohmann::json divergenceJson(const std::optional<Divergence>& d) {
  if (!d) return nullptr;
  return {
      {"tick", d->tick}, {"step", d->step},        {"sensor_time_s", d->sensor_time_s}, {"message", d->message},
      {"seq", d->seq},   {"field", d->diff.field}, {"recorded", d->diff.recorded},      {"replayed", d->diff.replayed}};
}

}  // namespace

void printReport(std::ostream& o, const ReportContext& ctx, const RecordedRun& run, const ReplayReport& r) {
  if (!ctx.quiet) {
    o << "replay: " << ctx.log_path << ": core built from firmware options '" << joined(ctx.firmware_args) << "'"
      << (ctx.counterfactual ? " (counterfactual)" : "") << "\n";
    o << "replay: " << r.ticks << " ticks (" << r.ticks_exact << " with recorded inputs, " << r.ticks_inferred
      << " inferred from COMMAND), " << r.commands_compared << " commands and " << r.decisions_compared
      << " step decisions compared; " << r.commands_differing << " commands and " << r.decisions_differing
      << " decisions differ";
    if (r.commands_missing) o << "; " << r.commands_missing << " ticks without a recorded COMMAND";
    if (r.ticks_after_last_command)
      o << "; " << r.ticks_after_last_command << " ticks after the log's last COMMAND not replayed";
    if (run.tick_inputs_dropped) o << "; the firmware dropped " << run.tick_inputs_dropped << " tick inputs";
    if (run.later_runs_ignored) o << "; a later firmware run in the log is not replayed";
    o << "\n";
    if (ctx.counterfactual) printStepTable(o, run, r);
  }
  if (!r.input_problem.empty()) o << "replay: stopped: " << r.input_problem << "\n";
  if (r.first) o << "replay: first divergence at " << divergenceText(*r.first) << "\n";
  if (r.first_command && r.first_decision) {
    const bool command_first = r.first->message == "COMMAND";
    const Divergence& other = command_first ? *r.first_decision : *r.first_command;
    o << "replay: first " << (command_first ? "decision" : "command") << " divergence at " << divergenceText(other)
      << "\n";
  }
  if (r.identical())
    o << "replay: identical: every COMMAND and STEP_DECISION bit for bit"
      << (r.ticks_inferred ? " (some inputs inferred)" : "") << "\n";
}

nlohmann::json reportJson(const ReportContext& ctx, const RecordedRun& run, const ReplayReport& r) {
  nlohmann::json j{
      {"log", ctx.log_path},
      {"firmware_args", std::vector<std::string>(ctx.firmware_args.begin() + (ctx.firmware_args.empty() ? 0 : 1),
                                                 ctx.firmware_args.end())},
      {"counterfactual", ctx.counterfactual},
      {"identical", r.identical()},
      {"ticks", r.ticks},
      {"ticks_exact", r.ticks_exact},
      {"ticks_inferred", r.ticks_inferred},
      {"commands_compared", r.commands_compared},
      {"commands_differing", r.commands_differing},
      {"commands_missing", r.commands_missing},
      {"ticks_after_last_command", r.ticks_after_last_command},
      {"decisions_compared", r.decisions_compared},
      {"decisions_differing", r.decisions_differing},
      {"tick_inputs_dropped", run.tick_inputs_dropped},
      {"input_problem", r.input_problem}};
  j["first_divergence"] = divergenceJson(r.first);
  j["first_command_divergence"] = divergenceJson(r.first_command);
  j["first_decision_divergence"] = divergenceJson(r.first_decision);
  nlohmann::json rec = nlohmann::json::array(), rep = nlohmann::json::array();
  for (const auto& d : run.decisions) rec.push_back(decisionJson(d));
  for (const auto& d : r.replayed_decisions) rep.push_back(decisionJson(d));
  j["recorded_decisions"] = rec;
  j["replayed_decisions"] = rep;
  return j;
}

}  // namespace biped::replay
