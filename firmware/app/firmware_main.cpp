// firmware: the walking robot's controller and supervisor as a process (see --help).
// Exit codes: 0 clean stop (signal or --duration), 1 set-up failure, 2 usage, 4 gain library
// integrity check failed.
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "app/firmware_loop.h"
#include "app/realtime_setup.h"
#include "app/stack_watermark.h"
#include "channels.h"
#include "common/cli_args.h"
#include "control/gait_hash.h"
#include "gait_library.h"

namespace {

std::atomic<bool> g_running{true};
void onSignal(int) { g_running.store(false); }

int usageError(const std::string& m) {
  std::cerr << "firmware: " << m << "\n";
  return biped::cli::kExitUsage;
}

void writeStats(std::ostream& o, const biped::FirmwareLoop& loop, const biped::LoopConfig& cfg, const char* rt,
                const biped::StackWatermark& stack) {
  using namespace biped;
  const LoopTiming& t = loop.timing();
  o << "{\n  \"rate_hz\": " << cfg.rate_hz << ",\n  \"clock\": \"" << (cfg.clock == ClockMode::kTimed ? "timed" : "lockstep")
    << "\",\n  \"realtime\": \"" << rt << "\",\n  \"stale_ms\": " << cfg.firmware.stale_ms << ",\n  \"ticks\": " << t.ticks() << ",\n  \"missed_deadlines\": " << t.missed()
    << ",\n  \"wakeup_latency_us\": {\"min\": " << t.latency().min << ", \"avg\": " << t.latency().avg()
    << ", \"p50\": " << t.latencyHistogram().percentile(50) << ", \"p99\": " << t.latencyHistogram().percentile(99)
    << ", \"max\": " << t.latency().max << "},\n  \"exec_time_us\": {\"min\": " << t.execution().min
    << ", \"avg\": " << t.execution().avg() << ", \"p50\": " << t.executionHistogram().percentile(50)
    << ", \"p99\": " << t.executionHistogram().percentile(99) << ", \"max\": " << t.execution().max
    << "},\n  \"states_received\": " << loop.statesReceived() << ",\n  \"valid_states\": " << loop.validator().accepted()
    << ",\n  \"ticks_with_new_state\": " << loop.ticksWithNewState() << ",\n  \"ticks_without_new_state\": "
    << loop.ticks() - loop.ticksWithNewState() << ",\n  \"states_superseded\": " << loop.statesSuperseded()
    << ",\n  \"loop_stack_high_water_bytes\": " << stack.highWaterBytes() << ",\n  \"drops\": {";
  for (int r = 0; r < kNumDropReasons; ++r)
    o << (r ? ", " : "") << "\"" << dropReasonName(static_cast<DropReason>(r)) << "\": " << loop.validator().drops(static_cast<DropReason>(r));
  o << "},\n  \"safe_mode_entries\": " << loop.core().safeModeEntries() << ",\n  \"safe_mode_entry_after_ms\": {\"last\": "
    << loop.core().lastSafeEntryAfterMs() << ", \"max\": " << loop.core().maxSafeEntryAfterMs() << "},\n  \"final_mode\": "
    << static_cast<int>(loop.core().mode()) << ",\n  \"steps\": " << loop.core().walking().stepsCompleted()
    << ",\n  \"p_hat_kg\": " << loop.core().walking().supervisor().pHat() << ",\n  \"publish_failures\": " << loop.publishFailures()
    << "\n}\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace biped;
  cli::Args args({{"lcm-url", true, std::string("LCM bus (default ") + channels::kDefaultUrl + ")", "URL"},
                  {"channel-prefix", true, "prefix of every channel name (keeps runs apart)", "P"},
                  {"rate-hz", true, "control rate, 500-5000 (default 1000)", "HZ"},
                  {"clock", true, "timed (hard timed loop, default) or lockstep (one tick per state)", "MODE"},
                  {"rt", false, "ask for SCHED_FIFO and mlockall (reports what it got)", ""},
                  {"cpu", true, "pin the loop to this CPU", "N"},
                  {"stale-ms", true, "no valid state this long puts the firmware in safe mode (default 20; 500 with --clock lockstep)", "MS"},
                  {"safe-mode", true, "zero (zero torque, default) or damping (u = -2 qd on fresh states)", "ACTION"},
                  {"supervisor", true, "off, binary, bracket (default), bank9 or bank401", "MODE"},
                  {"controller", true, "initial library controller (default 0)", "R"},
                  {"dwell-steps", true, "supervisor dwell time in steps (default 1)", "N"},
                  {"duration", true, "stop after this many seconds (default: run until SIGINT/SIGTERM)", "S"},
                  {"stats-json", true, "write the final statistics here", "FILE"},
                  {"quiet", false, "only errors and the final statistics", ""},
                  {"help", false, "show this help", ""}});
  if (!args.parse(argc, argv)) return usageError(args.error());
  if (args.has("help")) {
    std::cout << args.usage("firmware",
                            "Runs the HZD controller library and the adaptive supervisor in a hard timed loop,\n"
                            "reading STATE and publishing COMMAND, SUPERVISOR_STATUS and LOOP_TIMING over LCM.\n"
                            "Exit codes: 0 clean stop, 1 set-up failure, 2 usage, 4 gain library integrity failure.");
    return 0;
  }
  LoopConfig cfg;
  cfg.lcm_url = args.string("lcm-url", channels::kDefaultUrl);
  cfg.channel_prefix = args.string("channel-prefix");
  double cpu = -1, controller = 0, dwell = 1;
  if (!args.number("rate-hz", 1000, cfg.rate_hz) || !args.number("cpu", -1, cpu) ||
      !args.number("stale-ms", args.string("clock", "timed") == "lockstep" ? kLockstepStaleMs : kTimedStaleMs,
                   cfg.firmware.stale_ms) ||
      !args.number("controller", 0, controller) ||
      !args.number("dwell-steps", 1, dwell) || !args.number("duration", 0, cfg.duration_s))
    return usageError(args.error());
  if (cfg.rate_hz < 500 || cfg.rate_hz > 5000) return usageError("--rate-hz must be within [500, 5000]");
  if (cfg.firmware.stale_ms <= 0 || cfg.firmware.stale_ms > 10000) return usageError("--stale-ms must be in (0, 10000]");
  if (controller < 0 || controller >= gains::kGaitCount || controller != static_cast<int>(controller))
    return usageError("--controller must be an integer in [0, " + std::to_string(gains::kGaitCount - 1) + "]");
  if (dwell < 1 || dwell != static_cast<int>(dwell)) return usageError("--dwell-steps must be a positive integer");
  if (cfg.duration_s < 0) return usageError("--duration must be >= 0");
  const std::string clock = args.string("clock", "timed");
  if (clock == "lockstep") cfg.clock = ClockMode::kLockstep;
  else if (clock != "timed") return usageError("--clock must be timed or lockstep");
  const std::string safe = args.string("safe-mode", "zero");
  if (safe == "damping") cfg.firmware.safe_action = SafeAction::kDamping;
  else if (safe != "zero") return usageError("--safe-mode must be zero or damping");
  if (!parseSupervisorMode(args.string("supervisor", "bracket").c_str(), cfg.firmware.supervisor.mode) ||
      cfg.firmware.supervisor.mode == SupervisorMode::kRandom)
    return usageError("--supervisor must be off, binary, bracket, bank9 or bank401");
  cfg.firmware.initial_controller = static_cast<int>(controller);
  cfg.firmware.supervisor.fixed_controller = cfg.firmware.initial_controller;
  cfg.firmware.supervisor.dwell_steps = static_cast<int>(dwell);
  const bool quiet = args.has("quiet");

  // Start-up: the compiled gain library must be the one the generator wrote.
  const std::uint64_t hash = gaitLibraryHash(gains::kGaits, gains::kGaitCount);
  if (hash != gains::kLibraryHash) {
    std::fprintf(stderr, "firmware: gain library integrity check FAILED (computed %016llx, header says %016llx)\n",
                 static_cast<unsigned long long>(hash), static_cast<unsigned long long>(gains::kLibraryHash));
    return 4;
  }
  if (!quiet)
    std::fprintf(stderr, "firmware: gain library %d controllers, hash %016llx (revision %s) OK\n", gains::kGaitCount,
                 static_cast<unsigned long long>(hash), gains::kLibrarySourceRevision);

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::signal(SIGPIPE, SIG_IGN);
  // Static storage: the estimator bank and buffers live in .bss, not on the stack or the heap.
  static FirmwareLoop loop(gains::kGaits, gains::kGaitCount, hash, cfg);
  std::string error;
  if (!loop.start(error)) {
    std::cerr << "firmware: " << error << "\n";
    return 1;
  }
  RealtimeReport rt = setupRealtime(args.has("rt"), static_cast<int>(cpu));
  rt.text += "; " + setupReceiveThread(loop.receiveThread(), args.has("rt"), static_cast<int>(cpu));
  if (!quiet)
    std::fprintf(stderr, "firmware: %s, %s clock at %.0f Hz, supervisor %s, LCM %s, channels prefix '%s'\n",
                 rt.text.c_str(), clock.c_str(), cfg.rate_hz, supervisorModeName(cfg.firmware.supervisor.mode),
                 cfg.lcm_url.c_str(), cfg.channel_prefix.c_str());
  static StackWatermark stack;
  stack.paint();
  loop.run(g_running);
  loop.stop();

  writeStats(std::cout, loop, cfg, rt.text.c_str(), stack);
  if (args.has("stats-json")) {
    std::ofstream out(args.string("stats-json"));
    writeStats(out, loop, cfg, rt.text.c_str(), stack);
  }
  return 0;
}
