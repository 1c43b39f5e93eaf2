#include "commissioning/commission_from_logs.h"

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "log/lcm_log_reader.h"
#include "log/replay_engine.h"
#include "log/replay_setup.h"
#include "transport/core_messages.h"

namespace biped::commission {
namespace {

struct LoadedLog {
  std::string path;
  std::vector<replay::LogEvent> events;
  replay::RecordedRun run;
};

bool load(const std::string& path, const std::string& prefix, LoadedLog& out, std::string& error) {
  out.path = path;
  if (!replay::readLcmLog(path, out.events, error) || !replay::indexLog(out.events, prefix, out.run, error))
    return (error = path + ": " + error), false;
  return true;
}

std::string divergence(const LoadedLog& log, const replay::ReplayReport& r) {
  std::ostringstream m;
  m << log.path << ": this firmware does not reproduce the log (";
  if (!r.input_problem.empty())
    m << r.input_problem;
  else
    m << r.first->message << " diverged at tick " << r.first->tick << ", field " << r.first->diff.field;
  m << "; tools/replay " << log.path << " shows where): commission with the firmware that ran it";
  return m.str();
}

double walkedSeconds(const replay::RecordedRun& run) {
  if (run.decisions.size() < 2) return 0.0;
  return run.decisions.back().sensor_time_s - run.decisions.front().sensor_time_s;
}

// The identification walk: the pitch filter's mounting offset at the walk's end, as the firmware had it.
bool identify(const LoadedLog& log, WalkRecord& record, std::string& error) {
  auto setup = std::make_unique<replay::ReplaySetup>();
  if (!replay::setUpReplay(log.run, "", "", *setup, error)) return (error = log.path + ": " + error), false;
  record = WalkRecord{};
  std::int64_t safe_entries = 0;
  const replay::ReplayReport r = replay::runReplay(log.run, setup->config, false, [&](const FirmwareCore& core) {
    safe_entries = core.safeModeEntries();
    if (!isWalking(core.mode())) return;
    const StateEstimator& e = core.walking().estimator();
    record.estimated_pitch = e.estimatingPitch();
    record.imu_offset_rad = e.pitchFilter().mountingOffset();
    record.imu_offset_sigma_rad =
        std::sqrt(e.pitchFilter().covariance()(TorsoPitchFilter::kOffset, TorsoPitchFilter::kOffset));
  });
  if (!r.identical()) return (error = divergence(log, r)), false;
  if (safe_entries > 0)
    return (error = log.path + ": the firmware tripped into safe mode: commission a walk that walks"), false;
  return true;
}

}  // namespace

bool commissionFromLogs(const LogCommissionSettings& s, LogCommissionResult& out, std::string& error) {
  out = LogCommissionResult{};
  std::vector<std::unique_ptr<LoadedLog>> identification, calibration;
  for (const std::string& path : s.logs) {
    auto log = std::make_unique<LoadedLog>();
    if (!load(path, s.channel_prefix, *log, error)) return false;
    auto probe = std::make_unique<replay::ReplaySetup>();
    if (!replay::setUpReplay(log->run, "", "", *probe, error)) return error.insert(0, path + ": "), false;
    const bool supervised = probe->config.firmware.supervisor.mode != SupervisorMode::kOff;
    (supervised ? calibration : identification).push_back(std::move(log));
  }
  if (identification.empty())
    return (error = "no identification log (a walk with --supervisor off and a known load)"), false;
  if (calibration.size() != 1)
    return (error =
                "need exactly one calibration log (a walk with the supervisor on, carrying --calibration-kg); got " +
                std::to_string(calibration.size())),
           false;
  std::vector<WalkRecord> walks(identification.size());
  for (std::size_t i = 0; i < identification.size(); ++i) {
    if (s.progress) std::cerr << "commission: replaying " << identification[i]->path << " (identification)\n";
    if (!identify(*identification[i], walks[i], error)) return false;
    out.walked_s += walkedSeconds(identification[i]->run);
  }
  out.identification_logs = static_cast<int>(identification.size());
  RobotFileContents& c = out.contents;
  keepNominalModel(s.fit, c);
  combineImuOffsets(walks, c.identity);

  // The calibration walk, replayed with the offset known: what the estimate reads above the load.
  const LoadedLog& cal = *calibration.front();
  if (s.progress) std::cerr << "commission: replaying " << cal.path << " (calibration, the offset known)\n";
  auto setup = std::make_unique<replay::ReplaySetup>();
  if (!replay::setUpReplay(cal.run, "", "", *setup, error)) return (error = cal.path + ": " + error), false;
  if (setup->have_robot_file)
    return (error = cal.path + ": the calibration walk ran with a robot file; record it without one"), false;
  setup->robot_file.identity = c.identity;
  setup->robot_file.identity.payload_bias_kg = 0.0;
  setup->config.firmware.robot = &setup->robot_file.identity;
  applyRobotIdentity(setup->robot_file.identity, setup->config.firmware.estimation);
  applyRobotIdentity(setup->robot_file.identity, setup->config.firmware.supervisor);
  std::int64_t safe_entries = 0;
  const replay::ReplayReport r =
      replay::runReplay(cal.run, setup->config, false,
                        [&safe_entries](const FirmwareCore& core) { safe_entries = core.safeModeEntries(); });
  if (!r.input_problem.empty()) return (error = divergence(cal, r)), false;
  if (safe_entries > 0)
    return (error = cal.path + ": the firmware tripped into safe mode: commission a walk that walks"), false;
  // The decision taken at the end of step k sends step k + 1 (step_decision_t.step).
  for (const auto& d : r.replayed_decisions)
    if (d.step - 1 >= s.first_scored_step && d.p_hat_kg >= 0.0)
      out.calibration_errors_kg.push_back(d.p_hat_kg - s.calibration_kg);
  out.walked_s += walkedSeconds(cal.run);
  if (!setEstimateBias(out.calibration_errors_kg, c.identity, error)) return (error = cal.path + ": " + error), false;
  std::ostringstream procedure;
  procedure << "tools/commission --log: " << identification.size() << " identification log(s) (supervisor off), "
            << "1 calibration log carrying " << s.calibration_kg * 1e3 << " g, replayed through the firmware; "
            << out.walked_s << " s walked; model nominal";
  c.procedure = procedure.str();
  return true;
}

}  // namespace biped::commission
