#include "payload_schedule.h"

#include <cmath>
#include <cstdio>

#include "common/cli_args.h"

namespace biped::plant {
namespace {

// "STEP" or "STEP+SECONDS".
bool parseWhen(const std::string& text, int& step, double& seconds) {
  const std::size_t plus = text.find('+');
  double s = 0.0;
  seconds = 0.0;
  if (!cli::Args::parseNumber(text.substr(0, plus), s) || s < 0 || s > 1e6 || s != std::floor(s)) return false;
  if (plus != std::string::npos &&
      (!cli::Args::parseNumber(text.substr(plus + 1), seconds) || seconds < 0.0 || seconds > 60.0))
    return false;
  step = static_cast<int>(s);
  return true;
}

bool before(const PayloadChange& a, int step, double seconds) {
  return a.step < step || (a.step == step && a.time_in_step_s < seconds);
}

}  // namespace

bool PayloadSchedule::parse(const std::string& spec, PayloadSchedule& out, std::string& error) {
  std::vector<PayloadChange> changes;
  std::size_t start = 0;
  while (start <= spec.size()) {
    const std::size_t comma = spec.find(',', start);
    const std::string item = spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t colon = item.find(':');
    int step = 0;
    double seconds = 0.0, kg = 0.0;
    const bool ok = colon == std::string::npos ? cli::Args::parseNumber(item, kg)
                                               : parseWhen(item.substr(0, colon), step, seconds) &&
                                                     cli::Args::parseNumber(item.substr(colon + 1), kg);
    if (!ok) {
      error = "bad payload schedule entry '" + item + "' (expected KG, STEP:KG or STEP+SECONDS:KG)";
      return false;
    }
    if (kg < 0.0 || kg > 5.0) {
      error = "payload " + std::to_string(kg) + " kg is outside [0, 5] kg";
      return false;
    }
    if (!changes.empty() && !before(changes.back(), step, seconds)) {
      error = "payload schedule entries must be in increasing step and time order ('" + spec + "')";
      return false;
    }
    if (changes.empty() && (step != 0 || seconds != 0.0)) changes.push_back(PayloadChange{0, 0.0, 0.0});
    changes.push_back(PayloadChange{step, seconds, kg});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  out.changes_ = changes;
  return true;
}

bool PayloadSchedule::changesWithinSteps() const {
  for (const PayloadChange& c : changes_)
    if (c.time_in_step_s > 0.0) return true;
  return false;
}

std::string PayloadSchedule::describe() const {
  std::string s;
  char buf[96];
  for (const PayloadChange& c : changes_) {
    if (c.time_in_step_s > 0.0)
      std::snprintf(buf, sizeof buf, "%s%d+%.4g:%.4g", s.empty() ? "" : ",", c.step, c.time_in_step_s, c.kg);
    else
      std::snprintf(buf, sizeof buf, "%s%d:%.4g", s.empty() ? "" : ",", c.step, c.kg);
    s += buf;
  }
  return s;
}

}  // namespace biped::plant
