// firmware: the walking robot's controller and supervisor as a process (see --help).
// Exit codes: 0 clean stop (signal or --duration), 1 set-up failure (or --stats-json not written), 2 usage,
// 4 gain library integrity check failed, 5 robot file refused.
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "app/firmware_loop.h"
#include "app/firmware_options.h"
#include "app/firmware_stats.h"
#include "channels.h"
#include "commander/robot_file.h"
#include "common/cli_args.h"
#include "common/write_file.h"
#include "control/gait_hash.h"
#include "gait_library.h"
#include "platform/realtime_setup.h"
#include "platform/stack_watermark.h"

namespace {

std::atomic<bool> g_running{true};
void onSignal(int) { g_running.store(false); }

int usageError(const std::string& m) {
  std::cerr << "firmware: " << m << "\n";
  return biped::cli::kExitUsage;
}

// The robot's keys (--key-file or the default path) and the signed messages' clock window. A
// missing default file is no error (the firmware then rejects every operator command and takes
// unsigned states); an unsafe or malformed file, or a missing --key-file, is (exit 1).
int loadOperatorKeys(biped::cli::Args& args, biped::LoopConfig& cfg, bool quiet) {
  using namespace biped;
  double window_ms = 1000;
  if (!args.number("command-window-ms", 1000, window_ms)) return usageError(args.error());
  if (window_ms <= 0 || window_ms > 600000) return usageError("--command-window-ms must be in (0, 600000]");
  cfg.auth_window.behind_us = cfg.auth_window.ahead_us = static_cast<std::int64_t>(window_ms * 1000);
  cfg.auth_window.not_before_us = realtimeUs();
  if (!initCrypto()) {
    std::cerr << "firmware: libsodium cannot initialise\n";
    return 1;
  }
  const std::string path = args.string("key-file", defaultOperatorKeyPath());
  std::string error;
  const KeyFileStatus st = readOperatorKeys(path, cfg.operator_keys, error);
  if (st == KeyFileStatus::kError || (st == KeyFileStatus::kMissing && args.has("key-file"))) {
    std::cerr << "firmware: " << error << "\n";
    return 1;
  }
  if (st == KeyFileStatus::kMissing && !quiet) {
    std::cerr
        << "firmware: no operator key file (" << path
        << "): every ARM/DISARM request will be rejected and states taken unsigned (make one with firmware-keygen)\n";
  } else if (!quiet) {
    std::cerr << "firmware: operator key file " << path << ": key id";
    for (int i = 0; i < cfg.operator_keys.count; ++i) std::cerr << (i ? ", " : " ") << cfg.operator_keys.keys[i].id;
    std::cerr << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace biped;
  cli::Args args(firmwareOptionSpecs());
  if (!args.parse(argc, argv)) return usageError(args.error());
  if (args.has("help")) {
    std::cout << args.usage(
        "firmware",
        "Runs the HZD controller library and the adaptive supervisor in a hard timed loop,\n"
        "reading STATE and ARM and publishing COMMAND (loop thread), SUPERVISOR_STATUS,\n"
        "LOOP_TIMING and STEP_DECISION (telemetry thread) over LCM. Walking starts only when\n"
        "armed (--arm-at-start, or build/bin/firmware-arm); after any trip (docs/safety.md) it\n"
        "waits in safe mode to be armed again.\n"
        "Exit codes: 0 clean stop, 1 set-up failure or --stats-json not written, 2 usage, 4 gain library\n"
        "integrity failure, 5 robot file refused (another model, out of bounds, unreadable).");
    return 0;
  }
  const bool quiet = args.has("quiet");
  LoopConfig cfg;
  double cpu = -1;
  std::string error;
  if (!firmwareConfigFromArgs(args, gains::kGaitCount, cfg, error)) return usageError(error);
  if (!args.number("cpu", -1, cpu)) return usageError(args.error());
  const std::string clock = args.string("clock", "timed");
  if (const int rc = loadOperatorKeys(args, cfg, quiet); rc != 0) return rc;
  // Static: the loop keeps a pointer to the robot for its whole run.
  static RobotFileContents robot_file;
  bool have_robot_file = false;
  if (!readRobotFileOption(args, robot_file, have_robot_file, error)) {
    std::cerr << "firmware: " << error << "\n";
    return 5;
  }
  if (have_robot_file) {
    cfg.firmware.robot = &robot_file.identity;
    applyRobotIdentity(robot_file.identity, cfg.firmware.estimation);
    applyRobotIdentity(robot_file.identity, cfg.firmware.supervisor);
  }

  // Start-up: the compiled gain library must be the one the generator wrote.
  const std::uint64_t hash = gaitLibraryHash(gains::kGaits, gains::kGaitCount);
  if (hash != gains::kLibraryHash) {
    std::fprintf(stderr, "firmware: gain library integrity check FAILED (computed %016llx, header says %016llx)\n",
                 static_cast<unsigned long long>(hash), static_cast<unsigned long long>(gains::kLibraryHash));
    return 4;
  }
  if (!quiet && have_robot_file)
    std::fprintf(stderr, "firmware: robot file %s ('%s', hash %s): IMU offset %+.4f rad, estimate bias %+.1f g\n",
                 args.string("robot-file").c_str(), robot_file.name.c_str(),
                 hexHash(robot_file.identity.file_hash).c_str(), robot_file.identity.imu_offset_rad,
                 1e3 * robot_file.identity.payload_bias_kg);
  if (!quiet)
    std::fprintf(stderr, "firmware: gain library %d controllers, hash %016llx (revision %s) OK\n", gains::kGaitCount,
                 static_cast<unsigned long long>(hash), gains::kLibrarySourceRevision);

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::signal(SIGPIPE, SIG_IGN);
  // Static storage: the estimator bank and buffers live in .bss, not on the stack or the heap.
  static FirmwareLoop loop(gains::kGaits, gains::kGaitCount, hash, cfg);
  loop.setConfigRecord(firmwareConfigRecord(argc, argv, hash));
  if (!loop.start(error)) {
    std::cerr << "firmware: " << error << "\n";
    return 1;
  }
  RealtimeReport rt = setupRealtime(args.has("rt"), static_cast<int>(cpu));
  rt.text += "; " + (loop.receiver().hasOwnThread()
                         ? setupReceiveThread(loop.receiveThread(), args.has("rt"), static_cast<int>(cpu))
                         : std::string("states received on the loop thread (lockstep)"));
  rt.text += "; " + setupTelemetryThread(loop.telemetryThread(), static_cast<int>(cpu));
  if (cfg.command_send == CommandSend::kThread)
    rt.text += "; " + setupCommandThread(loop.commandThread(), args.has("rt"), static_cast<int>(cpu));
  rt.text += "; " + setupLibraryThreads(args.has("rt"), static_cast<int>(cpu));
  if (!quiet)
    std::fprintf(stderr, "firmware: %s, %s clock at %.0f Hz, supervisor %s, LCM %s, channels prefix '%s'\n",
                 rt.text.c_str(), clock.c_str(), cfg.rate_hz, supervisorModeName(cfg.firmware.supervisor.mode),
                 cfg.lcm_url.c_str(), cfg.channel_prefix.c_str());
  static StackWatermark stack;
  stack.paint();
  loop.run(g_running);
  loop.stop();

  writeFirmwareStats(std::cout, loop, cfg, rt.text.c_str(), stack);
  if (args.has("stats-json")) {
    std::ofstream out;
    if (!openForWriting(out, args.string("stats-json"), error)) {
      std::cerr << "firmware: " << error << "\n";
      return 1;
    }
    writeFirmwareStats(out, loop, cfg, rt.text.c_str(), stack);
    if (!finishWriting(out, args.string("stats-json"), error)) {
      std::cerr << "firmware: " << error << "\n";
      return 1;
    }
  }
  return 0;
}
