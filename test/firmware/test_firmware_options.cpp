// The firmware's options, one definition for the process and for tools/replay: the FIRMWARE_CONFIG
// record gives back the exact command line (cut, and said so, when too long), and the options
// make the configuration the firmware runs with (lockstep's stale limit, the timed loop's cap).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/firmware_options.h"
#include "gait_library.h"

namespace biped {
namespace {

bool configFrom(const std::vector<std::string>& words, LoopConfig& cfg, std::string& error) {
  std::vector<const char*> argv{"firmware"};
  for (const auto& w : words) argv.push_back(w.c_str());
  cli::Args args(firmwareOptionSpecs());
  if (!args.parse(static_cast<int>(argv.size()), argv.data())) {
    error = args.error();
    return false;
  }
  return firmwareConfigFromArgs(args, gains::kGaitCount, cfg, error);
}

TEST(FirmwareOptions, RecordGivesBackTheCommandLine) {
  const char* argv[] = {"firmware", "--clock", "lockstep", "--supervisor", "bank9", "--arm-at-start", "--stale-ms=300"};
  const biped_lcm::firmware_config_t r = firmwareConfigRecord(7, argv, 0x1234);
  EXPECT_EQ(r.library_hash, 0x1234);
  EXPECT_FALSE(r.args_truncated);
  const std::vector<std::string> back = firmwareConfigArgs(r);
  EXPECT_EQ(back, (std::vector<std::string>{"--clock", "lockstep", "--supervisor", "bank9", "--arm-at-start",
                                            "--stale-ms=300"}));
}

TEST(FirmwareOptions, LongCommandLineIsCutAndSaysSo) {
  const std::string big(3000, 'x');
  const char* argv[] = {"firmware", "--channel-prefix", big.c_str(), "--supervisor", big.c_str()};
  const biped_lcm::firmware_config_t r = firmwareConfigRecord(5, argv, 0);
  EXPECT_TRUE(r.args_truncated);
  // The whole arguments that fitted (4096 bytes: the first three), none cut in half.
  EXPECT_EQ(firmwareConfigArgs(r), (std::vector<std::string>{"--channel-prefix", big, "--supervisor"}));
}

TEST(FirmwareOptions, ConfigurationAsTheFirmwareRunsIt) {
  LoopConfig cfg;
  std::string error;
  ASSERT_TRUE(configFrom({"--clock", "lockstep", "--supervisor", "bank9", "--dwell-steps", "2"}, cfg, error)) << error;
  EXPECT_EQ(cfg.clock, ClockMode::kLockstep);
  EXPECT_EQ(cfg.firmware.stale_ms, kLockstepStaleMs);
  EXPECT_EQ(cfg.firmware.supervisor.mode, SupervisorMode::kBank9);
  EXPECT_EQ(cfg.firmware.supervisor.dwell_steps, 2);
  EXPECT_EQ(coreConfig(cfg).stale_tick_cap_ms, 0.0);  // lockstep: uncapped
  EXPECT_EQ(cfg.command_send, CommandSend::kLoop);    // lockstep: the loop sends, no spin
  EXPECT_EQ(cfg.wake_early_us, 0.0);
  // A later option wins (what replay --with relies on); the timed loop caps silence at 2 periods.
  cfg = LoopConfig{};
  ASSERT_TRUE(configFrom({"--supervisor", "bank9", "--supervisor", "off", "--rate-hz", "2000"}, cfg, error)) << error;
  EXPECT_EQ(cfg.firmware.supervisor.mode, SupervisorMode::kOff);
  EXPECT_EQ(cfg.firmware.stale_ms, kTimedStaleMs);
  EXPECT_DOUBLE_EQ(coreConfig(cfg).stale_tick_cap_ms, 1.0);
  // The timed clock's defaults: the sender thread and a 30 us early wake-up (docs/timing.md).
  EXPECT_EQ(cfg.command_send, CommandSend::kThread);
  EXPECT_DOUBLE_EQ(cfg.wake_early_us, 30.0);
  cfg = LoopConfig{};
  ASSERT_TRUE(configFrom({"--command-send", "loop", "--wake-early-us", "0"}, cfg, error)) << error;
  EXPECT_EQ(cfg.command_send, CommandSend::kLoop);
  EXPECT_EQ(cfg.wake_early_us, 0.0);
}

TEST(FirmwareOptions, BadValuesAreUsageErrors) {
  LoopConfig cfg;
  std::string error;
  EXPECT_FALSE(configFrom({"--supervisor", "random"}, cfg, error));
  EXPECT_NE(error.find("--supervisor"), std::string::npos) << error;
  EXPECT_FALSE(configFrom({"--controller", "99"}, cfg, error));
  EXPECT_FALSE(configFrom({"--rate-hz", "100"}, cfg, error));
  EXPECT_FALSE(configFrom({"--clock", "sundial"}, cfg, error));
  EXPECT_FALSE(configFrom({"--wake-early-us", "500"}, cfg, error));
  EXPECT_FALSE(configFrom({"--wake-early-us", "-1"}, cfg, error));
  EXPECT_FALSE(configFrom({"--wake-early-us", "30", "--clock", "lockstep"}, cfg, error));
  EXPECT_NE(error.find("timed clock"), std::string::npos) << error;
  cfg = LoopConfig{};
  ASSERT_TRUE(configFrom({"--wake-early-us", "30"}, cfg, error)) << error;
  EXPECT_DOUBLE_EQ(cfg.wake_early_us, 30.0);
}

}  // namespace
}  // namespace biped
