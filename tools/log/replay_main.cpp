// replay: runs the firmware's core on an LCM log's recorded inputs and checks its outputs bit for
// bit (see --help). Exit codes: 0 identical, 1 diverged, 2 usage or unreadable log.
#include <cstdio>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/firmware_options.h"
#include "commander/robot_file.h"
#include "common/cli_args.h"
#include "common/write_file.h"
#include "gait_library.h"
#include "log/replay_engine.h"
#include "log/replay_report.h"

namespace {

constexpr int kExitDiverged = 1;

const char* kHelp =
    "Runs the firmware's core (firmware/commander/firmware_core.*, the commander the loop drives) on the\n"
    "inputs recorded in LOG (an LCM log from tools/sil's lcm-record, or any recorder of the bus), in\n"
    "one process with no bus: every STATE goes through the firmware's own reception (validation,\n"
    "finite-difference velocities), and each tick gets the state, clock, arm/disarm requests and fault\n"
    "the firmware's loop gave it (TICK_INPUT records, published by the firmware's telemetry thread).\n"
    "The core is built from the options the firmware ran with (FIRMWARE_CONFIG record) and the gain\n"
    "library compiled into this binary (its hash must match the log's). Every COMMAND and\n"
    "STEP_DECISION it makes is compared with the log's, field by field, bit for bit; the first\n"
    "divergence is reported with its tick, step, field and both values. Replaying an old log with\n"
    "new code is a regression check: it diverges where the code's behaviour changed. Not checked:\n"
    "SUPERVISOR_STATUS and LOOP_TIMING (wall-clock timing, which a replay cannot reproduce). Files\n"
    "the options name are read from where the firmware read them.\n"
    "\n"
    "Exact: lockstep logs (one tick per state) and real-time logs alike, as long as every tick's\n"
    "TICK_INPUT is in the log (the firmware counts any its ring dropped; the report says how many\n"
    "ticks were inferred). Without TICK_INPUT (logs from before it existed) a tick's inputs are\n"
    "inferred from its COMMAND: exact for a lockstep walk, approximate for a real-time one (clock to\n"
    "the microsecond, reception at the tick, ARM timing from the recorder's clock).\n"
    "\n"
    "Counterfactual replay (--with OPTIONS, e.g. --with '--supervisor bank9'): the same recorded\n"
    "states through a core with other firmware options, and a per-step table of the decisions,\n"
    "recorded against replayed. The plant is not in the loop: the states stay those of the recorded\n"
    "run, whatever the new core commands. It tells what the changed firmware would have estimated,\n"
    "monitored and decided on the same sensor data, and the first tick and step where it would have\n"
    "acted differently. Up to that point the comparison is exact; after the first differing command\n"
    "the robot would have moved differently, so later states, and the decisions on them, are not\n"
    "what that firmware would have seen. It cannot tell whether the robot would have walked or\n"
    "fallen, its energy or speed, or anything the plant decides: for that, run tools/sil with the\n"
    "option.\n"
    "\n"
    "Exit codes: 0 identical, 1 diverged (or the replay could not give the core the firmware's\n"
    "input), 2 usage, an unreadable log, a log from another gain library, or a --json file that\n"
    "cannot be written.";

std::vector<std::string> splitWords(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

int usage(const std::string& m) {
  std::cerr << "replay: " << m << "\n";
  return biped::cli::kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace biped;
  cli::Args args({{"log", true, "the LCM log (or as the first argument)", "FILE"},
                  {"channel-prefix", true, "the run's channel prefix (default none)", "P"},
                  {"firmware-args", true, "the firmware's options, for a log without FIRMWARE_CONFIG (replaces the recorded ones)", "'OPTIONS'"},
                  {"with", true, "counterfactual: firmware options added to the recorded ones (later wins), e.g. '--supervisor bank9'", "'OPTIONS'"},
                  {"infer-inputs", false, "ignore the log's TICK_INPUT records and infer each tick's inputs from its COMMAND, as for a log from an older firmware", ""},
                  {"json", true, "write the report as JSON here", "FILE"},
                  {"quiet", false, "only the verdict", ""},
                  {"help", false, "show this help", ""}});
  // replay LOG [OPTIONS]: the log first (or --log FILE anywhere).
  std::vector<const char*> opts{argv[0]};
  std::string log_path;
  for (int i = 1; i < argc; ++i) {
    if (i == 1 && std::string(argv[i]).rfind("--", 0) != 0) log_path = argv[i];
    else opts.push_back(argv[i]);
  }
  if (!args.parse(static_cast<int>(opts.size()), opts.data())) return usage(args.error());
  if (args.has("help")) {
    std::cout << args.usage("replay LOG", kHelp);
    return 0;
  }
  if (log_path.empty()) log_path = args.string("log");
  if (log_path.empty()) return usage("which log? (replay LOG, see --help)");

  std::vector<replay::LogEvent> events;
  replay::RecordedRun run;
  std::string error;
  if (!replay::readLcmLog(log_path, events, error) || !replay::indexLog(events, args.string("channel-prefix"), run, error))
    return usage(error);

  std::vector<std::string> fw_args;
  if (args.has("firmware-args")) {
    fw_args = splitWords(args.string("firmware-args"));
  } else if (run.config) {
    if (run.config->args_truncated) return usage("the log's FIRMWARE_CONFIG was cut (command line too long): pass --firmware-args");
    if (static_cast<std::uint64_t>(run.config->library_hash) != gains::kLibraryHash) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "the log's firmware ran gain library %016llx, this replay has %016llx",
                    static_cast<unsigned long long>(run.config->library_hash), static_cast<unsigned long long>(gains::kLibraryHash));
      return usage(buf);
    }
    fw_args = firmwareConfigArgs(*run.config);
  } else {
    return usage("the log has no FIRMWARE_CONFIG record (an older firmware): pass its options with --firmware-args");
  }
  const std::vector<std::string> with = splitWords(args.string("with"));
  std::vector<std::string> all{"firmware"};
  all.insert(all.end(), fw_args.begin(), fw_args.end());
  all.insert(all.end(), with.begin(), with.end());
  std::vector<const char*> fw_argv;
  fw_argv.reserve(all.size());
  for (const auto& s : all) fw_argv.push_back(s.c_str());
  cli::Args fw(firmwareOptionSpecs());
  LoopConfig cfg;
  if (!fw.parse(static_cast<int>(fw_argv.size()), fw_argv.data()) || !firmwareConfigFromArgs(fw, gains::kGaitCount, cfg, error))
    return usage("firmware options: " + (error.empty() ? fw.error() : error));
  // The robot file the firmware ran with (or --with --robot-file FILE): the same identity.
  static RobotFileContents robot_file;
  bool have_robot_file = false;
  if (!readRobotFileOption(fw, robot_file, have_robot_file, error)) return usage("firmware options: " + error);
  if (have_robot_file) {
    cfg.firmware.robot = &robot_file.identity;
    applyRobotIdentity(robot_file.identity, cfg.firmware.estimation);
  }

  const replay::ReplayReport report = replay::runReplay(run, cfg, args.has("infer-inputs"));
  const replay::ReportContext ctx{log_path, all, !with.empty(), args.has("quiet")};
  replay::printReport(std::cout, ctx, run, report);
  if (args.has("json") && !writeTextFile(args.string("json"), replay::reportJson(ctx, run, report).dump(2) + "\n", error)) {
    std::cerr << "replay: " << error << "\n";
    return cli::kExitUsage;
  }
  return report.identical() ? 0 : kExitDiverged;
}
