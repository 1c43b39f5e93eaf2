// How tools/replay tells what it found: the verdict, the first divergence and, for a
// counterfactual replay, the per-step decisions recorded against replayed; as text and as JSON.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "log/replay_engine.h"

namespace biped::replay {

struct ReportContext {
  std::string log_path;
  std::vector<std::string> firmware_args;  // what the replayed core was built from
  bool counterfactual = false;
  bool quiet = false;
};

void printReport(std::ostream& o, const ReportContext& ctx, const RecordedRun& run, const ReplayReport& r);
nlohmann::json reportJson(const ReportContext& ctx, const RecordedRun& run, const ReplayReport& r);

}  // namespace biped::replay
