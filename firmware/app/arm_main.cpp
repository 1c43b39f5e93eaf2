// firmware-arm: sends arm (or disarm) requests to a running firmware on the ARM channel.
// A request is accepted on the firmware's next fresh, non-tripping state and expires after its
// --arm-valid-ms, so --repeat/--interval-ms keep asking while a plant comes up.
// Exit codes: 0 sent, 1 LCM set-up failure, 2 usage.
#include <lcm/lcm.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>
#include <vector>

#include "biped_lcm/arm_command_t.hpp"
#include "channels.h"
#include "lcm_bus.h"
#include "common/cli_args.h"

int main(int argc, char** argv) {
  using namespace biped;
  cli::Args args({{"lcm-url", true, std::string("LCM bus (default ") + channels::kDefaultUrl + ")", "URL"},
                  {"channel-prefix", true, "prefix of every channel name", "P"},
                  {"disarm", false, "send a disarm request instead (trips the firmware into safe mode)", ""},
                  {"repeat", true, "send this many requests (default 1)", "N"},
                  {"interval-ms", true, "between repeated requests (default 20)", "MS"},
                  {"help", false, "show this help", ""}});
  if (!args.parse(argc, argv)) {
    std::cerr << "firmware-arm: " << args.error() << "\n";
    return cli::kExitUsage;
  }
  if (args.has("help")) {
    std::cout << args.usage("firmware-arm",
                            "Sends arm_command_t requests on the ARM channel (docs/safety.md).\n"
                            "Exit codes: 0 sent, 1 LCM set-up failure, 2 usage.");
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
  const std::string url = args.string("lcm-url", channels::kDefaultUrl);
  lcm_t* lcm = biped::openLcmBus(url.c_str());
  if (lcm == nullptr) {
    std::cerr << "firmware-arm: cannot open LCM at '" << url << "'\n";
    return 1;
  }
  const std::string channel = args.string("channel-prefix") + channels::kArm;
  biped_lcm::arm_command_t m{};
  m.action = args.has("disarm") ? biped_lcm::arm_command_t::ACTION_DISARM : biped_lcm::arm_command_t::ACTION_ARM;
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(m.getEncodedSize()));
  int failures = 0;
  for (int i = 0; i < static_cast<int>(repeat); ++i) {
    m.seq = i + 1;
    m.utime = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
                  .count();
    m.encode(buf.data(), 0, static_cast<int>(buf.size()));
    if (lcm_publish(lcm, channel.c_str(), buf.data(), static_cast<unsigned>(buf.size())) != 0) ++failures;
    if (i + 1 < static_cast<int>(repeat))
      std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(interval * 1000)));
  }
  lcm_destroy(lcm);
  if (failures) std::fprintf(stderr, "firmware-arm: %d of %d publishes failed\n", failures, static_cast<int>(repeat));
  return failures ? 1 : 0;
}
