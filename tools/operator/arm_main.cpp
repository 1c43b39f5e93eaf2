// firmware-arm: sends signed arm (or disarm) requests to a running firmware on the ARM channel.
// Each request carries the operator's key id, a sender id and a CLOCK_REALTIME timestamp
// (strictly increasing), signed with the key (common/message_auth.h); the firmware acts only on
// requests signed with a key it holds. A request is accepted on the firmware's next fresh,
// non-tripping state and expires after its --arm-valid-ms, so --repeat/--interval-ms keep asking
// while a plant comes up.
// Exit codes: 0 sent, 1 set-up failure (LCM, key file), 2 usage.
#include <lcm/lcm.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include "transport/message_auth.h"
#include "transport/operator_key.h"
#include "biped_lcm/arm_command_t.hpp"
#include "channels.h"
#include "common/cli_args.h"
#include "transport/lcm_bus.h"

int main(int argc, char** argv) {
  using namespace biped;
  cli::Args args({{"lcm-url", true, std::string("LCM bus (default ") + channels::kDefaultUrl + ")", "URL"},
                  {"channel-prefix", true, "prefix of every channel name", "P"},
                  {"disarm", false, "send a disarm request instead (trips the firmware into safe mode)", ""},
                  {"repeat", true, "send this many requests (default 1)", "N"},
                  {"interval-ms", true, "between repeated requests (default 20)", "MS"},
                  {"key-file", true, "the operator's key file (firmware-keygen; default $BIPED_OPERATOR_KEY, else ~/.config/biped/operator.key)", "FILE"},
                  {"key-id", true, "sign with this key of the file (default: its newest)", "N"},
                  {"sender-id", true, "this tool's sender id: the firmware keeps a replay window per sender (default 1)", "N"},
                  {"help", false, "show this help", ""}});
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
  double repeat = 1, interval = 20, key_id = -1, sender = 1;
  if (!args.number("repeat", 1, repeat) || !args.number("interval-ms", 20, interval) ||
      !args.number("key-id", -1, key_id) || !args.number("sender-id", 1, sender)) {
    std::cerr << "firmware-arm: " << args.error() << "\n";
    return cli::kExitUsage;
  }
  if (repeat < 1 || repeat != static_cast<int>(repeat) || interval < 0) {
    std::cerr << "firmware-arm: --repeat must be a positive integer and --interval-ms >= 0\n";
    return cli::kExitUsage;
  }
  if (sender != static_cast<std::int32_t>(sender) || key_id != static_cast<std::int32_t>(key_id)) {
    std::cerr << "firmware-arm: --sender-id and --key-id are 32-bit integers\n";
    return cli::kExitUsage;
  }
  if (!initCrypto()) {
    std::cerr << "firmware-arm: libsodium cannot initialise\n";
    return 1;
  }
  const std::string key_path = args.string("key-file", defaultOperatorKeyPath());
  OperatorKeyRing ring;
  std::string error;
  if (readOperatorKeys(key_path, ring, error) != KeyFileStatus::kOk) {
    std::cerr << "firmware-arm: " << error<< "\n";
    return 1;
  }
  const OperatorKey* key = args.has("key-id") ? ring.find(static_cast<std::int32_t>(key_id)) : ring.newest();
  if (key == nullptr) {
    std::cerr << "firmware-arm: no key id " << static_cast<int>(key_id) << " in " << key_path << "\n";
    return 1;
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
  std::array<std::uint8_t, 256> buf{};
  int failures = 0;
  std::int64_t last_us = 0;
  for (int i = 0; i < static_cast<int>(repeat); ++i) {
    m.seq = i + 1;
    m.utime = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
                  .count();
    const std::int64_t ts = std::max(realtimeUs(), last_us + 1);  // strictly increasing, even if the clock steps back
    last_us = ts;
    const int n = signMessage(m, *key, static_cast<std::int32_t>(sender), ts, channel.c_str(), buf.data(),
                              static_cast<int>(buf.size()));
    if (n < 0 || lcm_publish(lcm, channel.c_str(), buf.data(), static_cast<unsigned>(n)) != 0) ++failures;
    if (i + 1 < static_cast<int>(repeat))
      std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(interval * 1000)));
  }
  lcm_destroy(lcm);
  if (failures) std::fprintf(stderr, "firmware-arm: %d of %d publishes failed\n", failures, static_cast<int>(repeat));
  return failures ? 1 : 0;
}
