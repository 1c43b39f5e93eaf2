// The plant's payload over a walk: a fixed mass, or changes at given steps ("picked up at step
// 10, put down at step 25"), at a step's start or at a time within it ("picked up 0.38 s into
// step 10"). Spec: "0.25" or "0:0,10:0.3,25+0.38:0" (STEP:KG or STEP+SECONDS:KG, in order).
// A time past the step's end takes effect at the next step's start.
#pragma once

#include <string>
#include <vector>

namespace biped::plant {

struct PayloadChange {
  int step = 0;                 // 0-based step index
  double time_in_step_s = 0.0;  // from the step's start (its touchdown); 0: at the start
  double kg = 0.0;
};

class PayloadSchedule {
 public:
  PayloadSchedule() = default;
  explicit PayloadSchedule(double fixed_kg) : changes_{{0, 0.0, fixed_kg}} {}

  // Parses a spec; returns false with a message on bad input.
  static bool parse(const std::string& spec, PayloadSchedule& out, std::string& error);

  // The mass `time_in_step_s` after the start of `step`.
  double massAt(int step, double time_in_step_s) const {
    double m = changes_.empty() ? 0.0 : changes_.front().kg;
    for (const PayloadChange& c : changes_)
      if (c.step < step || (c.step == step && c.time_in_step_s <= time_in_step_s)) m = c.kg;
    return m;
  }
  double massAtStep(int step) const { return massAt(step, 0.0); }
  // True when some change falls inside a step (not at its start).
  bool changesWithinSteps() const;
  const std::vector<PayloadChange>& changes() const { return changes_; }
  std::string describe() const;

 private:
  std::vector<PayloadChange> changes_{{0, 0.0, 0.0}};
};

}  // namespace biped::plant
