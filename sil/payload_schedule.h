// The plant's payload over a walk: a fixed mass, or changes at given steps ("picked up at step
// 10, put down at step 25"). Spec: "0.25" or "0:0,10:0.3,25:0" (step:kg, steps ascending).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace biped::plant {

class PayloadSchedule {
 public:
  PayloadSchedule() = default;
  explicit PayloadSchedule(double fixed_kg) : changes_{{0, fixed_kg}} {}

  // Parses a spec; returns false with a message on bad input.
  static bool parse(const std::string& spec, PayloadSchedule& out, std::string& error);

  double massAtStep(int step) const {
    double m = changes_.empty() ? 0.0 : changes_.front().second;
    for (const auto& c : changes_)
      if (c.first <= step) m = c.second;
    return m;
  }
  const std::vector<std::pair<int, double>>& changes() const { return changes_; }
  std::string describe() const;

 private:
  std::vector<std::pair<int, double>> changes_{{0, 0.0}};
};

}  // namespace biped::plant
