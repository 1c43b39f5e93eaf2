// What every operator tool shares: the operator's key (from --key-file, else the default path),
// the bus, and signing with a timestamp that strictly increases (the firmware's replay window is
// per sender), even if the clock steps back.
#pragma once

#include <lcm/lcm.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>

#include "channels.h"
#include "common/cli_args.h"
#include "transport/lcm_bus.h"
#include "transport/message_auth.h"
#include "transport/operator_key.h"

namespace biped::operator_tools {

// The options every operator tool takes.
inline std::vector<cli::OptionSpec> linkOptionSpecs() {
  return {{"lcm-url", true, std::string("LCM bus (default ") + channels::kDefaultUrl + ")", "URL"},
          {"channel-prefix", true, "prefix of every channel name", "P"},
          {"key-file", true,
           "the operator's key file (firmware-keygen; default $BIPED_OPERATOR_KEY, else ~/.config/biped/operator.key)",
           "FILE"},
          {"key-id", true, "sign with this key of the file (default: its newest)", "N"},
          {"sender-id", true, "this tool's sender id: the firmware keeps a replay window per sender (default 1)", "N"}};
}

class OperatorLink {
 public:
  OperatorLink() = default;
  OperatorLink(const OperatorLink&) = delete;
  OperatorLink& operator=(const OperatorLink&) = delete;
  ~OperatorLink() {
    if (lcm_) lcm_destroy(lcm_);
  }

  // Reads the key and opens the bus; false with a message (usage errors set *usage).
  bool open(cli::Args& args, std::string& error, bool& usage) {
    usage = false;
    double key_id = -1, sender = 1;
    if (!args.number("key-id", -1, key_id) || !args.number("sender-id", 1, sender)) {
      usage = true;
      error = args.error();
      return false;
    }
    if (sender != static_cast<std::int32_t>(sender) || key_id != static_cast<std::int32_t>(key_id)) {
      usage = true;
      error = "--sender-id and --key-id are 32-bit integers";
      return false;
    }
    sender_ = static_cast<std::int32_t>(sender);
    if (!initCrypto()) {
      error = "libsodium cannot initialise";
      return false;
    }
    const std::string key_path = args.string("key-file", defaultOperatorKeyPath());
    if (readOperatorKeys(key_path, ring_, error) != KeyFileStatus::kOk) return false;
    key_ = args.has("key-id") ? ring_.find(static_cast<std::int32_t>(key_id)) : ring_.newest();
    if (key_ == nullptr) {
      error = "no key id " + std::to_string(static_cast<int>(key_id)) + " in " + key_path;
      return false;
    }
    const std::string url = args.string("lcm-url", channels::kDefaultUrl);
    lcm_ = openLcmBus(url.c_str());
    if (lcm_ == nullptr) {
      error = "cannot open LCM at '" + url + "'";
      return false;
    }
    prefix_ = args.string("channel-prefix");
    return true;
  }

  // Signs msg for prefix + channel and publishes it; false if either fails.
  template <typename Msg>
  bool send(Msg& msg, const char* channel) {
    const std::string name = prefix_ + channel;
    const std::int64_t ts = std::max(realtimeUs(), last_us_ + 1);
    last_us_ = ts;
    const int n = signMessage(msg, *key_, sender_, ts, name.c_str(), buf_.data(), static_cast<int>(buf_.size()));
    return n >= 0 && lcm_publish(lcm_, name.c_str(), buf_.data(), static_cast<unsigned>(n)) == 0;
  }

  lcm_t* lcm() { return lcm_; }
  const std::string& prefix() const { return prefix_; }

 private:
  OperatorKeyRing ring_;
  const OperatorKey* key_ = nullptr;
  std::int32_t sender_ = 1;
  lcm_t* lcm_ = nullptr;
  std::string prefix_;
  std::int64_t last_us_ = 0;
  std::array<std::uint8_t, 256> buf_{};
};

}  // namespace biped::operator_tools
