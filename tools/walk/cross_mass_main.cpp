// cross-mass: every library controller on every true payload, N steps each (see --help).
#include <atomic>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include "common/cli_args.h"
#include "common/json_writer.h"
#include "common/write_file.h"
#include "gait_library.h"
#include "walk/walk_session.h"

int main(int argc, char** argv) {
  using namespace biped;
  cli::Args args({{"steps", true, "steps per run (default 100)", "N"},
                  {"jobs", true, "parallel runs (default 2)", "N"},
                  {"json", true, "write the matrix here", "FILE"},
                  {"control-mode", true, "firmware (default) or ideal", "MODE"},
                  {"help", false, "show this help", ""}});
  if (!args.parse(argc, argv)) {
    std::cerr << "cross-mass: " << args.error() << "\n";
    return cli::kExitUsage;
  }
  if (args.has("help")) {
    std::cout << args.usage("cross-mass",
                            "Runs each controller r of the compiled library on each true payload equal to a library\n"
                            "mass, and reports falls and the steady energy per step (mean of the last 10 steps).");
    return 0;
  }
  double steps = 100, jobs = 2;
  if (!args.number("steps", 100, steps) || !args.number("jobs", 2, jobs) || steps < 1 || jobs < 1) {
    std::cerr << "cross-mass: " << (args.error().empty() ? "--steps and --jobs must be positive" : args.error())
              << "\n";
    return cli::kExitUsage;
  }
  const int n = gains::kGaitCount;
  struct Cell {
    bool fell = false;
    int steps = 0;
    double energy = 0.0, duration = 0.0, length = 0.0;
    std::string reason;
  };
  std::vector<Cell> cells(n * n);
  std::atomic<int> next{0}, done{0};
  std::mutex print;
  auto worker = [&] {
    for (int job = next++; job < n * n; job = next++) {
      const int r = job / n, m = job % n;
      walk::WalkOptions o;
      o.steps = static_cast<int>(steps);
      o.controller = r;
      o.payload = plant::PayloadSchedule(gains::kGaits[m].nominal_payload_kg);
      o.mode =
          args.string("control-mode", "firmware") == "ideal" ? walk::ControlMode::kIdeal : walk::ControlMode::kFirmware;
      const walk::WalkResult res = walk::runWalk(gains::kGaits, n, o);
      Cell& c = cells[job];
      c.fell = res.fell;
      c.reason = res.fall_reason;
      c.steps = res.steps_completed;
      c.energy = walk::steadyEnergyPerStep(res);
      if (!res.steps.empty()) {
        c.duration = res.steps.back().duration_s;
        c.length = res.steps.back().length_m;
      }
      std::lock_guard<std::mutex> lock(print);
      std::cerr << "cross-mass: [" << ++done << "/" << n * n << "] controller " << r << " on "
                << gains::kGaits[m].nominal_payload_kg * 1000
                << " g: " << (c.fell ? "FELL (" + c.reason + ")" : "walked") << ", " << c.energy << " J/step\n";
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(static_cast<std::size_t>(jobs));
  for (int j = 0; j < static_cast<int>(jobs); ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();

  int falls = 0;
  for (const Cell& c : cells) falls += c.fell;
  std::cout << "cross-mass: " << n << " controllers x " << n << " payloads, " << static_cast<int>(steps)
            << " steps each: " << falls << " falls\n";
  if (args.has("json")) {
    std::ofstream o;
    std::string error;
    if (!openForWriting(o, args.string("json"), error)) {
      std::cerr << "cross-mass: " << error << "\n";
      return 1;
    }
    o << "{\n  \"steps\": " << static_cast<int>(steps) << ",\n  \"library_hash\": \"" << std::hex << gains::kLibraryHash
      << std::dec << "\",\n  \"control_mode\": " << json::quoted(args.string("control-mode", "firmware"))
      << ",\n  \"masses_kg\": [";
    for (int i = 0; i < n; ++i) o << (i ? ", " : "") << json::number(gains::kGaits[i].nominal_payload_kg);
    o << "],\n  \"cells\": [\n";
    for (int job = 0; job < n * n; ++job) {
      const Cell& c = cells[job];
      o << "    {\"controller\": " << job / n << ", \"payload_index\": " << job % n
        << ", \"fell\": " << (c.fell ? "true" : "false") << ", \"steps_completed\": " << c.steps
        << ", \"steady_energy_J\": " << json::number(c.energy) << ", \"step_duration_s\": " << json::number(c.duration)
        << ", \"step_length_m\": " << json::number(c.length)
        << ", \"fall_reason\": " << (c.fell ? json::quoted(c.reason) : "null") << "}"
        << (job + 1 < n * n ? ",\n" : "\n");
    }
    o << "  ]\n}\n";
    if (!finishWriting(o, args.string("json"), error)) {
      std::cerr << "cross-mass: " << error << "\n";
      return 1;
    }
  }
  return falls == 0 ? 0 : 3;
}
