// firmware-arm: sends signed arm (or disarm) requests to a running firmware on the ARM channel.
// Each request carries the operator's key id, a sender id and a CLOCK_REALTIME timestamp
// (strictly increasing), signed with the key (common/message_auth.h); the firmware acts only on
// requests signed with a key it holds. A request is accepted on the firmware's next fresh,
// non-tripping state and expires after its --arm-valid-ms, so --repeat/--interval-ms keep asking
// while a plant comes up.
// Exit codes: 0 sent, 1 set-up failure (LCM, key file), 2 usage.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include "biped_lcm/arm_command_t.hpp"
#include "operator/operator_link.h"

int main(int argc, char** argv) {
  using namespace biped;
  std::vector<cli::OptionSpec> specs = operator_tools::linkOptionSpecs();
  specs.insert(specs.end(), {{"disarm", false, "send a disarm request instead (trips the firmware into safe mode)", ""},
                             {"repeat", true, "send this many requests (default 1)", "N"},
                             {"interval-ms", true, "between repeated requests (default 20)", "MS"},
                             {"help", false, "show this help", ""}});
  cli::Args args(specs);
  if (!args.parse(argc, argv)) {
    std::cerr << "firmware-arm: " << args.error() << "\n";
    return cli::kExitUsage;
  }
  if (args.has("help")) {
    std::cout << args.usage("firmware-arm",
                            "Sends signed arm_command_t requests on the ARM channel (docs/safety.md).\n"
                            "Exit codes: 0 sent, 1 set-up failure (LCM, key file), 2 usage.");
    return 0;
  }
  double repeat = 1, interval = 20;
  if (!args.number("repeat", 1, repeat) || !args.number("interval-ms", 20, interval)) {
    std::cerr << "firmware-arm: " << args.error() << "\n";
    return cli::kExitUsage;
  }
  if (repeat < 1 || repeat != static_cast<int>(repeat) || interval < 0) {
    std::cerr << "firmware-arm: --repeat must be a positive integer and --interval-ms >= 0\n";
    return cli::kExitUsage;
  }
  operator_tools::OperatorLink link;
  std::string error;
  bool usage = false;
  if (!link.open(args, error, usage)) {
    std::cerr << "firmware-arm: " << error << "\n";
    return usage ? cli::kExitUsage : 1;
  }
  biped_lcm::arm_command_t m{};
  m.action = args.has("disarm") ? biped_lcm::arm_command_t::ACTION_DISARM : biped_lcm::arm_command_t::ACTION_ARM;
  int failures = 0;
  for (int i = 0; i < static_cast<int>(repeat); ++i) {
    m.seq = i + 1;
    m.utime = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
                  .count();
    if (!link.send(m, channels::kArm)) ++failures;
    if (i + 1 < static_cast<int>(repeat))
      std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(interval * 1000)));
  }
  if (failures) std::fprintf(stderr, "firmware-arm: %d of %d publishes failed\n", failures, static_cast<int>(repeat));
  return failures ? 1 : 0;
}
