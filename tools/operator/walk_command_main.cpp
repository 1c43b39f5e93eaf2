// firmware-walk: sends the operator's signed speed command (walk_command_t on WALK_COMMAND) to a
// running firmware: once (--speed), or step by step along a schedule (--schedule STEP:M/S,...),
// following the firmware's own STEP_DECISIONs: the entry for step s is sent when the decision of
// step s - 1 arrives, so it is in place when step s starts (a command acts from the next step on).
// The firmware takes it only when it walks its speed library (firmware --speed), inside the
// library's range, approached at the regulator's acceleration limit (docs/walking-speed.md).
// Exit codes: 0 sent (every entry of the schedule), 1 set-up failure (LCM, key file) or the
// schedule not finished by --timeout-s, 2 usage.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include "biped_lcm/step_decision_t.hpp"
#include "biped_lcm/walk_command_t.hpp"
#include "operator/operator_link.h"
#include "walk/speed_schedule.h"

namespace {

using namespace biped;

struct Follower {
  int last_step = -1;  // the newest decision's step
  static void onDecision(const lcm_recv_buf_t* rbuf, const char*, void* self) {
    biped_lcm::step_decision_t d{};
    if (d.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) return;
    auto* f = static_cast<Follower*>(self);
    if (d.step > f->last_step) f->last_step = d.step;
  }
};

bool sendSpeed(operator_tools::OperatorLink& link, double speed, std::int64_t seq) {
  biped_lcm::walk_command_t m{};
  m.seq = seq;
  m.utime = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
                .count();
  m.speed_mps = speed;
  return link.send(m, channels::kWalkCommand);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<cli::OptionSpec> specs = operator_tools::linkOptionSpecs();
  specs.insert(specs.end(),
               {{"speed", true, "send this speed (m/s) once", "M/S"},
                {"schedule", true,
                 "a speed schedule STEP:M/S,... from step 0 (e.g. 0:0.4,10:0.8,25:0.6), sent along the firmware's "
                 "STEP_DECISIONs",
                 "SPEC"},
                {"repeat", true, "with --speed: send it this many times (default 1)", "N"},
                {"interval-ms", true, "between repeated commands (default 20)", "MS"},
                {"timeout-s", true, "with --schedule: give up after this many seconds (default 600)", "S"},
                {"quiet", false, "print nothing but errors", ""},
                {"help", false, "show this help", ""}});
  cli::Args args(specs);
  if (!args.parse(argc, argv)) {
    std::cerr << "firmware-walk: " << args.error() << "\n";
    return cli::kExitUsage;
  }
  if (args.has("help")) {
    std::cout << args.usage("firmware-walk",
                            "Sends signed walk_command_t speed commands on WALK_COMMAND (docs/walking-speed.md).\n"
                            "Exit codes: 0 sent, 1 set-up failure or schedule not finished in time, 2 usage.");
    return 0;
  }
  if (args.has("speed") == args.has("schedule")) {
    std::cerr << "firmware-walk: give --speed M/S or --schedule SPEC\n";
    return cli::kExitUsage;
  }
  double repeat = 1, interval = 20, timeout = 600, speed = 0;
  if (!args.number("repeat", 1, repeat) || !args.number("interval-ms", 20, interval) ||
      !args.number("timeout-s", 600, timeout) || !args.number("speed", 0, speed)) {
    std::cerr << "firmware-walk: " << args.error() << "\n";
    return cli::kExitUsage;
  }
  if (repeat < 1 || repeat != static_cast<int>(repeat) || interval < 0 || timeout <= 0) {
    std::cerr << "firmware-walk: --repeat must be a positive integer, --interval-ms >= 0, --timeout-s > 0\n";
    return cli::kExitUsage;
  }
  walk::SpeedSchedule schedule;
  std::string error;
  if (args.has("schedule") && !walk::SpeedSchedule::parse(args.string("schedule"), schedule, error)) {
    std::cerr << "firmware-walk: --schedule: " << error << "\n";
    return cli::kExitUsage;
  }
  if (args.has("speed") && !(speed > 0.0)) {
    std::cerr << "firmware-walk: --speed must be > 0 (the firmware refuses speeds outside its library's range)\n";
    return cli::kExitUsage;
  }
  operator_tools::OperatorLink link;
  bool usage = false;
  if (!link.open(args, error, usage)) {
    std::cerr << "firmware-walk: " << error << "\n";
    return usage ? cli::kExitUsage : 1;
  }
  const bool quiet = args.has("quiet");
  std::int64_t seq = 0;
  if (args.has("speed")) {
    int failures = 0;
    for (int i = 0; i < static_cast<int>(repeat); ++i) {
      if (!sendSpeed(link, speed, ++seq)) ++failures;
      if (i + 1 < static_cast<int>(repeat))
        std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(interval * 1000)));
    }
    if (failures)
      std::fprintf(stderr, "firmware-walk: %d of %d publishes failed\n", failures, static_cast<int>(repeat));
    return failures ? 1 : 0;
  }
  Follower follower;
  const std::string decisions = link.prefix() + channels::kStepDecision;
  if (lcm_subscribe(link.lcm(), decisions.c_str(), &Follower::onDecision, &follower) == nullptr) {
    std::cerr << "firmware-walk: cannot subscribe to " << decisions << "\n";
    return 1;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  std::size_t next = 0;
  const auto& changes = schedule.changes();
  while (next < changes.size()) {
    // Step 0's entry at once; step s's when step s - 1 has started.
    while (next < changes.size() && changes[next].step - 1 <= follower.last_step) {
      if (!sendSpeed(link, changes[next].speed_mps, ++seq)) {
        std::cerr << "firmware-walk: publish failed\n";
        return 1;
      }
      if (!quiet)
        std::printf("firmware-walk: step %d: %.3f m/s sent (the firmware is at step %d)\n", changes[next].step,
                    changes[next].speed_mps, follower.last_step);
      std::fflush(stdout);
      ++next;
    }
    if (next == changes.size()) break;
    if (std::chrono::steady_clock::now() > deadline) {
      std::cerr << "firmware-walk: timed out at step " << follower.last_step << ", " << changes.size() - next
                << " schedule entries not sent\n";
      return 1;
    }
    lcm_handle_timeout(link.lcm(), 100);
  }
  return 0;
}
