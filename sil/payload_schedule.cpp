#include "payload_schedule.h"

#include <cstdio>

#include "common/cli_args.h"

namespace biped::plant {

bool PayloadSchedule::parse(const std::string& spec, PayloadSchedule& out, std::string& error) {
  std::vector<std::pair<int, double>> changes;
  std::size_t start = 0;
  while (start <= spec.size()) {
    const std::size_t comma = spec.find(',', start);
    const std::string item = spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t colon = item.find(':');
    double step = 0.0, kg = 0.0;
    const bool ok = colon == std::string::npos
                        ? cli::Args::parseNumber(item, kg)
                        : cli::Args::parseNumber(item.substr(0, colon), step) && cli::Args::parseNumber(item.substr(colon + 1), kg);
    if (!ok || step < 0 || step != static_cast<double>(static_cast<int>(step))) {
      error = "bad payload schedule entry '" + item + "' (expected KG or STEP:KG)";
      return false;
    }
    if (kg < 0.0 || kg > 5.0) {
      error = "payload " + std::to_string(kg) + " kg is outside [0, 5] kg";
      return false;
    }
    if (!changes.empty() && static_cast<int>(step) <= changes.back().first) {
      error = "payload schedule steps must increase ('" + spec + "')";
      return false;
    }
    if (changes.empty() && step != 0.0) changes.emplace_back(0, 0.0);
    changes.emplace_back(static_cast<int>(step), kg);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  out.changes_ = changes;
  return true;
}

std::string PayloadSchedule::describe() const {
  std::string s;
  char buf[64];
  for (const auto& c : changes_) {
    std::snprintf(buf, sizeof buf, "%s%d:%.4g", s.empty() ? "" : ",", c.first, c.second);
    s += buf;
  }
  return s;
}

}  // namespace biped::plant
