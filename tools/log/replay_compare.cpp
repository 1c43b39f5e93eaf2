#include "log/replay_compare.h"

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace biped::replay {

std::string exactDouble(double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g (0x%016" PRIx64 ")", v, bits);
  return buf;
}

namespace {

// Collects the first difference; later fields are not looked at once one differs.
class Comparer {
 public:
  void integer(const char* name, std::int64_t a, std::int64_t b) {
    if (!diff_ && a != b) diff_ = FieldDiff{name, std::to_string(a), std::to_string(b)};
  }
  void real(const std::string& name, double a, double b) {
    // Bit for bit (a NaN equals the same NaN, +0 differs from -0): compare the 64-bit patterns.
    std::uint64_t x = 0, y = 0;
    std::memcpy(&x, &a, sizeof x);
    std::memcpy(&y, &b, sizeof y);
    if (!diff_ && x != y) diff_ = FieldDiff{name, exactDouble(a), exactDouble(b)};
  }
  template <std::size_t N>
  void reals(const char* name, const double (&a)[N], const double (&b)[N]) {
    for (std::size_t i = 0; i < N; ++i) real(std::string(name) + "[" + std::to_string(i) + "]", a[i], b[i]);
  }
  std::optional<FieldDiff> result() const { return diff_; }

 private:
  std::optional<FieldDiff> diff_;
};

}  // namespace

std::optional<FieldDiff> compareCommand(const biped_lcm::motor_command_t& a, const biped_lcm::motor_command_t& b) {
  Comparer c;
  c.integer("seq", a.seq, b.seq);
  c.integer("utime", a.utime, b.utime);
  c.integer("state_seq", a.state_seq, b.state_seq);
  c.integer("mode", a.mode, b.mode);
  c.integer("controller_index", a.controller_index, b.controller_index);
  c.reals("torque", a.torque, b.torque);
  return c.result();
}

std::optional<FieldDiff> compareDecision(const biped_lcm::step_decision_t& a, const biped_lcm::step_decision_t& b) {
  Comparer c;
  c.integer("seq", a.seq, b.seq);
  c.integer("utime", a.utime, b.utime);
  c.integer("step", a.step, b.step);
  c.real("sensor_time_s", a.sensor_time_s, b.sensor_time_s);
  c.integer("mode", a.mode, b.mode);
  c.integer("window_closed", a.window_closed, b.window_closed);
  c.integer("previous_controller", a.previous_controller, b.previous_controller);
  c.integer("chosen_controller", a.chosen_controller, b.chosen_controller);
  c.integer("candidate_count", a.candidate_count, b.candidate_count);
  c.real("p_hat_kg", a.p_hat_kg, b.p_hat_kg);
  c.reals("candidates_kg", a.candidates_kg, b.candidates_kg);
  c.reals("monitoring", a.monitoring, b.monitoring);
  c.integer("restarts", a.restarts, b.restarts);
  c.real("gait_speed_mps", a.gait_speed_mps, b.gait_speed_mps);
  c.real("commanded_speed_mps", a.commanded_speed_mps, b.commanded_speed_mps);
  return c.result();
}

}  // namespace biped::replay
