// The firmware's command-line options and the loop configuration they make: one definition, used
// by the firmware process and by tools/replay (which parses the options a log's firmware ran with,
// from its FIRMWARE_CONFIG record, to build the very same core).
#pragma once

#include <string>
#include <vector>

#include "app/firmware_loop.h"
#include "biped_lcm/firmware_config_t.hpp"
#include "common/cli_args.h"

namespace biped {

std::vector<cli::OptionSpec> firmwareOptionSpecs();

// Fills cfg from parsed options; false with a usage message in error on bad values.
// gait_count: the compiled library's size (for --controller).
bool firmwareConfigFromArgs(cli::Args& args, int gait_count, LoopConfig& cfg, std::string& error);

// The FIRMWARE_CONFIG record of a command line (argv[1..argc-1], NUL-separated), and back.
biped_lcm::firmware_config_t firmwareConfigRecord(int argc, const char* const* argv, std::uint64_t library_hash);
std::vector<std::string> firmwareConfigArgs(const biped_lcm::firmware_config_t& record);

}  // namespace biped
