#include "log/replay_setup.h"

#include <cstdio>
#include <sstream>

#include "app/firmware_options.h"
#include "common/cli_args.h"
#include "gait_library.h"

namespace biped::replay {

std::vector<std::string> splitWords(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

bool setUpReplay(const RecordedRun& run, const std::string& firmware_args, const std::string& with, ReplaySetup& out,
                 std::string& error) {
  std::vector<std::string> fw_args;
  if (!firmware_args.empty()) {
    fw_args = splitWords(firmware_args);
  } else if (run.config) {
    if (run.config->args_truncated)
      return (error = "the log's FIRMWARE_CONFIG was cut (command line too long): pass --firmware-args"), false;
    if (static_cast<std::uint64_t>(run.config->library_hash) != gains::kLibraryHash) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "the log's firmware ran gain library %016llx, this replay has %016llx",
                    static_cast<unsigned long long>(run.config->library_hash),
                    static_cast<unsigned long long>(gains::kLibraryHash));
      return (error = buf), false;
    }
    fw_args = firmwareConfigArgs(*run.config);
  } else {
    error = "the log has no FIRMWARE_CONFIG record (an older firmware): pass its options with --firmware-args";
    return false;
  }
  const std::vector<std::string> added = splitWords(with);
  out.argv = {"firmware"};
  out.argv.insert(out.argv.end(), fw_args.begin(), fw_args.end());
  out.argv.insert(out.argv.end(), added.begin(), added.end());
  std::vector<const char*> argv;
  argv.reserve(out.argv.size());
  for (const auto& s : out.argv) argv.push_back(s.c_str());
  cli::Args fw(firmwareOptionSpecs());
  if (!fw.parse(static_cast<int>(argv.size()), argv.data()) ||
      !firmwareConfigFromArgs(fw, gains::kGaitCount, out.config, error)) {
    error = "firmware options: " + (error.empty() ? fw.error() : error);
    return false;
  }
  // The robot file the firmware ran with (or --with --robot-file FILE): the same identity.
  if (!readRobotFileOption(fw, out.robot_file, out.have_robot_file, error))
    return (error = "firmware options: " + error), false;
  if (out.have_robot_file) {
    out.config.firmware.robot = &out.robot_file.identity;
    applyRobotIdentity(out.robot_file.identity, out.config.firmware.estimation);
    applyRobotIdentity(out.robot_file.identity, out.config.firmware.supervisor);
  }
  // The file the options name may have changed since the run: the replay would then run another
  // robot than the log's without saying so. A counterfactual --robot-file is another robot on purpose.
  const bool file_replaced = with.find("--robot-file") != std::string::npos;
  const std::uint64_t loaded = out.have_robot_file ? out.robot_file.identity.file_hash : 0;
  if (run.robot_file_hash && !file_replaced && static_cast<std::uint64_t>(*run.robot_file_hash) != loaded) {
    error =
        "the log's firmware ran robot file " + hexHash(static_cast<std::uint64_t>(*run.robot_file_hash)) +
        (out.have_robot_file ? ", the file its options name now hashes " + hexHash(loaded) + " (changed since the run?)"
                             : ", and its options name none (pass it with --with '--robot-file FILE')");
    return false;
  }
  return true;
}

}  // namespace biped::replay
