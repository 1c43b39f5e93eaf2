// sil-plant: the ODE plant as a process on LCM (see --help). Publishes STATE and PLANT_TRUTH,
// applies COMMAND. Lockstep: state k, wait for the command answering k, integrate one tick.
// Real time: wall-clock paced, last command held, zero torque when it is older than 10 ms.
// Exit codes: 0 all steps walked, 3 fall, 5 the firmware stopped answering, 1 set-up failure, 2 usage.
#include <lcm/lcm.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>

#include "biped_lcm/motor_command_t.hpp"
#include "biped_lcm/plant_truth_t.hpp"
#include "biped_lcm/robot_state_t.hpp"
#include "biped_lcm/supervisor_status_t.hpp"
#include "channels.h"
#include "common/cli_args.h"
#include "common/json_writer.h"
#include "gait_library.h"
#include "ode/ode_plant.h"
#include "ode/sensor_truth_source.h"
#include "payload_schedule.h"
#include "robot_profile.h"
#include "sensors/robot_sensors.h"
#include "sensor_faults.h"

namespace {

using namespace biped;
std::atomic<bool> g_running{true};
void onSignal(int) { g_running = false; }

int usageError(const std::string& m) {
  std::cerr << "sil-plant: " << m << "\n";
  return cli::kExitUsage;
}

std::int64_t monoNs() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

struct Inbox {
  biped_lcm::motor_command_t command{};
  bool have_command = false;
  std::int64_t command_ns = 0;
  std::int64_t commands = 0, bad_commands = 0;
  std::map<int, double> p_hat_by_step;  // supervisor status: estimate after each step
  std::map<int, bool> at_edge_by_step;
  int keep_steps = 0;  // record the estimate only for the first this many steps (0: all)
};

void onCommand(const lcm_recv_buf_t* rbuf, const char*, void* user) {
  auto* in = static_cast<Inbox*>(user);
  biped_lcm::motor_command_t c{};
  if (c.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) {
    ++in->bad_commands;
    return;
  }
  for (double t : c.torque)
    if (!std::isfinite(t)) {
      ++in->bad_commands;
      return;
    }
  in->command = c;
  in->have_command = true;
  in->command_ns = monoNs();
  ++in->commands;
}

void onStatus(const lcm_recv_buf_t* rbuf, const char*, void* user) {
  auto* in = static_cast<Inbox*>(user);
  biped_lcm::supervisor_status_t s{};
  if (s.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) return;
  if (s.candidate_count > 0 && (in->keep_steps <= 0 || s.step <= in->keep_steps)) {
    in->p_hat_by_step[s.step] = s.p_hat_kg;
    in->at_edge_by_step[s.step] = s.at_edge;
  }
}

std::int8_t fallCode(const std::string& reason) {
  if (reason.find("hip") != std::string::npos) return biped_lcm::plant_truth_t::FALL_HIP_LOW;
  if (reason.find("torso") != std::string::npos) return biped_lcm::plant_truth_t::FALL_TORSO;
  if (reason.find("slip") != std::string::npos) return biped_lcm::plant_truth_t::FALL_SLIP;
  if (reason.find("stall") != std::string::npos || reason.find("long") != std::string::npos) return biped_lcm::plant_truth_t::FALL_STALL;
  if (reason.find("scuff") != std::string::npos) return biped_lcm::plant_truth_t::FALL_SCUFF;
  if (reason.find("NaN") != std::string::npos || reason.find("finite") != std::string::npos) return biped_lcm::plant_truth_t::FALL_NUMERIC;
  return biped_lcm::plant_truth_t::FALL_OTHER;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<cli::OptionSpec> specs = {{"lcm-url", true, std::string("LCM bus (default ") + channels::kDefaultUrl + ")", "URL"},
                  {"channel-prefix", true, "prefix of every channel name", "P"},
                  {"payload-kg", true, "fixed true payload (default 0)", "KG"},
                  {"payload-schedule", true, "payload changes, e.g. 0:0,10:0.3,25:0 (step:kg)", "SPEC"},
                  {"mode", true, "lockstep (default) or realtime", "MODE"},
                  {"dt", true, "ODE time step (default 1e-4 s)", "S"},
                  {"control-dt", true, "one tick (default 1e-3 s)", "S"},
                  {"friction", true, "ground friction coefficient (default 0.8)", "MU"},
                  {"steps", true, "stop after this many steps (default 30)", "N"},
                  {"duration", true, "or after this much simulated time", "S"},
                  {"controller", true, "start on this library controller's limit cycle (default 0)", "R"},
                  {"command-timeout", true, "lockstep: give up when a command takes longer (default 2 s)", "S"},
                  {"angle-noise", true, "sensor noise on angles, rad (default 0)", "RAD"},
                  {"rate-noise", true, "sensor noise on rates, rad/s (default 0)", "RAD/S"},
                  {"quantization", true, "encoder resolution, rad (default 0)", "RAD"},
                  {"latency-ticks", true, "publish the state one tick late: 0 or 1 (default 0)", "N"},
                  {"imu-bias", true, "constant torso pitch bias, rad", "RAD"},
                  {"imu-noise", true, "torso pitch noise, rad", "RAD"},
                  {"nan-dropout", true, "per-tick probability of a 5-tick NaN dropout of one joint", "P"},
                  {"glitch-tick", true, "tick of a one-tick encoder jump (left knee)", "K"},
                  {"glitch-rad", true, "size of that jump, rad", "RAD"},
                  {"loss", true, "probability that a state message is lost", "P"},
                  {"duplicate", true, "probability that a state message is sent twice", "P"},
                  {"reorder", true, "probability that a state is sent after the next one (realtime)", "P"},
                  {"delay-spike-prob", true, "per-tick probability of a publication delay spike", "P"},
                  {"delay-spike-ms", true, "length of a delay spike, ms", "MS"},
                  {"unanswered-ms", true, "lockstep with faults: advance on the last command after this wait (default 2)", "MS"},
                  {"fault-seed", true, "seed of the injected faults (default 1)", "N"},
                  {"keep-steps", true, "per-step records kept for the report: the first N (default 0: all)", "N"},
                  {"republish-ms", true, "lockstep: send the waiting state again this often (default 100)", "MS"},
                  {"json", true, "write the walk report here (walk's format)", "FILE"},
                  {"quiet", false, "no per-step output", ""},
                  {"help", false, "show this help", ""}};
  for (const cli::OptionSpec& o : sim::robotProfileOptionSpecs()) specs.push_back(o);
  cli::Args args(specs);
  if (!args.parse(argc, argv)) return usageError(args.error());
  if (args.has("help")) {
    std::cout << args.usage("sil-plant", "The ODE plant of the robot on LCM.\n"
                                         "Exit codes: 0 all steps walked, 3 fall, 5 firmware stopped answering, 1 set-up, 2 usage.");
    return 0;
  }
  sim::RobotProfileOptions robot_options;
  std::string profile_error;
  if (!sim::parseRobotProfileOptions(args, robot_options, profile_error)) return usageError(profile_error);
  const sim::RobotProfile robot = sim::drawRobotProfile(robot_options);
  sim::OdePlantOptions popt;
  popt.truth_errors = robot.truth;  // the robot as it is (all 1 for the ideal profile)
  double payload = 0, steps = 30, duration = 0, controller = 0, timeout = 2, control_dt = 1e-3, latency = 0;
  sim::SensorFaultOptions faults;
  if (!args.number("payload-kg", 0, payload) || !args.number("dt", popt.dt_s, popt.dt_s) ||
      !args.number("control-dt", 1e-3, control_dt) || !args.number("friction", popt.friction_mu, popt.friction_mu) ||
      !args.number("steps", 30, steps) || !args.number("duration", 0, duration) ||
      !args.number("controller", 0, controller) || !args.number("command-timeout", 2, timeout) ||
      !args.number("angle-noise", 0, faults.angle_noise_rad) || !args.number("rate-noise", 0, faults.rate_noise_radps) ||
      !args.number("quantization", 0, faults.quantization_rad) || !args.number("latency-ticks", 0, latency))
    return usageError(args.error());
  sim::TransportFaultOptions tfaults;
  double glitch_tick = -1, unanswered_ms = 2, fault_seed = 1, keep_steps = 0, republish_ms = 100;
  if (!args.number("imu-bias", 0, faults.imu_bias_rad) || !args.number("imu-noise", 0, faults.imu_noise_rad) ||
      !args.number("nan-dropout", 0, faults.nan_dropout_prob) || !args.number("glitch-tick", -1, glitch_tick) ||
      !args.number("glitch-rad", 0, faults.glitch_rad) || !args.number("loss", 0, tfaults.loss_prob) ||
      !args.number("duplicate", 0, tfaults.duplicate_prob) || !args.number("reorder", 0, tfaults.reorder_prob) ||
      !args.number("delay-spike-prob", 0, tfaults.delay_spike_prob) || !args.number("delay-spike-ms", 0, tfaults.delay_spike_ms) ||
      !args.number("unanswered-ms", 2, unanswered_ms) || !args.number("fault-seed", 1, fault_seed) ||
      !args.number("keep-steps", 0, keep_steps) || !args.number("republish-ms", 100, republish_ms))
    return usageError(args.error());
  for (double p : {faults.nan_dropout_prob, tfaults.loss_prob, tfaults.duplicate_prob, tfaults.reorder_prob, tfaults.delay_spike_prob})
    if (p < 0 || p > 1) return usageError("fault probabilities must be within [0, 1]");
  if (tfaults.delay_spike_ms < 0 || tfaults.delay_spike_ms > 1000 || faults.imu_noise_rad < 0 || unanswered_ms <= 0)
    return usageError("--delay-spike-ms must be within [0, 1000], --imu-noise >= 0, --unanswered-ms > 0");
  if (keep_steps < 0 || keep_steps != static_cast<int>(keep_steps) || republish_ms <= 0)
    return usageError("--keep-steps must be an integer >= 0 and --republish-ms > 0");
  popt.max_step_records = static_cast<int>(keep_steps);
  faults.glitch_tick = static_cast<std::int64_t>(glitch_tick);
  faults.seed = static_cast<std::uint64_t>(fault_seed);
  tfaults.seed = static_cast<std::uint64_t>(fault_seed) + 7919;
  const std::string mode = args.string("mode", "lockstep");
  if (mode != "lockstep" && mode != "realtime") return usageError("--mode must be lockstep or realtime");
  if (popt.dt_s <= 0 || popt.dt_s > control_dt) return usageError("--dt must be in (0, control-dt]");
  if (control_dt < 1e-4 || control_dt > 0.01) return usageError("--control-dt must be within [1e-4, 0.01]");
  if (popt.friction_mu <= 0) return usageError("--friction must be positive");
  if (steps < 1 || steps != static_cast<int>(steps)) return usageError("--steps must be a positive integer");
  if (duration < 0 || timeout <= 0) return usageError("--duration must be >= 0 and --command-timeout > 0");
  if (controller < 0 || controller >= gains::kGaitCount || controller != static_cast<int>(controller))
    return usageError("--controller must be an integer in [0, " + std::to_string(gains::kGaitCount - 1) + "]");
  if (faults.angle_noise_rad < 0 || faults.rate_noise_radps < 0 || faults.quantization_rad < 0 || (latency != 0 && latency != 1))
    return usageError("noise and quantization must be >= 0, --latency-ticks 0 or 1");
  faults.latency_ticks = static_cast<int>(latency);
  plant::PayloadSchedule schedule(payload);
  if (args.has("payload-schedule")) {
    if (args.has("payload-kg")) return usageError("give --payload-kg or --payload-schedule, not both");
    std::string error;
    if (!plant::PayloadSchedule::parse(args.string("payload-schedule"), schedule, error)) return usageError(error);
  } else if (payload < 0 || payload > 5) {
    return usageError("--payload-kg must be within [0, 5]");
  }

  const std::string url = args.string("lcm-url", channels::kDefaultUrl), prefix = args.string("channel-prefix");
  lcm_t* lcm = lcm_create(url.c_str());
  if (lcm == nullptr) {
    std::cerr << "sil-plant: cannot open LCM at '" << url << "'\n";
    return 1;
  }
  Inbox inbox;
  inbox.keep_steps = static_cast<int>(keep_steps);
  const std::string state_ch = prefix + channels::kState, truth_ch = prefix + channels::kPlantTruth;
  lcm_subscribe(lcm, (prefix + channels::kCommand).c_str(), onCommand, &inbox);
  lcm_subscribe(lcm, (prefix + channels::kSupervisorStatus).c_str(), onStatus, &inbox);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);

  sim::OdePlant plant(popt, [schedule](int k) { return schedule.massAtStep(k); });
  const GaitParameters& start = gains::kGaits[static_cast<int>(controller)];
  plant.reset(Eigen::Map<const Vec7<double>>(start.fixed_point), Eigen::Map<const Vec7<double>>(start.fixed_point + 7), kLeftLeg);
  sim::RobotSensors robot_sensors(robot.sensors, 1.0 / control_dt, robot.sensor_seed);
  sim::SensorFaults sensor(faults);  // fault injection, on top of the profile's sensors
  sim::TransportFaults bus(tfaults);
  const bool faults_on = bus.any() || faults.nan_dropout_prob > 0 || faults.glitch_tick >= 0 || faults.imu_bias_rad != 0 ||
                         faults.imu_noise_rad > 0;
  std::int64_t faulted_ticks = 0, lost = 0, duplicated = 0, reordered = 0, delayed = 0, unanswered = 0;
  std::vector<std::uint8_t> held_message;

  std::vector<int> step_controller;
  int current_controller = static_cast<int>(controller);
  plant.onStep([&](const sim::StepRecord&) {
    if (keep_steps <= 0 || step_controller.size() < static_cast<std::size_t>(keep_steps)) step_controller.push_back(current_controller);
  });

  std::vector<std::uint8_t> buf(4096);
  std::int64_t states_sent = 0;  // every state message put on the bus
  int state_len = 0;  // the last state as published (buf), for a lockstep re-send
  auto sendState = [&](const std::uint8_t* data, int len) {
    ++states_sent;
    lcm_publish(lcm, state_ch.c_str(), data, static_cast<unsigned>(len));
  };
  auto publishState = [&](std::int64_t seq) {
    bool faulted = false;
    const SensedState s = sensor.apply(robot_sensors.sample(sim::sensorTruth(plant)), seq, faulted);
    biped_lcm::robot_state_t m{};
    m.seq = seq;
    m.utime = static_cast<std::int64_t>(std::llround(plant.time() * 1e6)) + 1;  // strictly increasing from 1
    m.has_joint_velocity = s.has_joint_velocity;
    for (int j = 0; j < kNumPhysicalJoints; ++j) {
      m.joint_position[j] = s.joint_position[j];
      m.joint_velocity[j] = s.has_joint_velocity ? s.joint_velocity[j] : 0.0;
    }
    m.imu_pitch = s.torso_pitch;
    m.gyro_pitch_rate = s.torso_pitch_rate;
    m.accel[0] = s.accel[0];
    m.accel[1] = s.accel[1];
    m.foot_contact[0] = s.foot_contact[0];
    m.foot_contact[1] = s.foot_contact[1];
    const int n = m.encode(buf.data(), 0, static_cast<int>(buf.size()));
    state_len = n;
    const sim::TransportFaults::Decision d = bus.next();
    faulted = faulted || d.drop || d.duplicate || d.reorder || d.delay_ms > 0;
    faulted_ticks += faulted;
    if (d.delay_ms > 0) {
      ++delayed;
      const std::int64_t until = monoNs() + static_cast<std::int64_t>(d.delay_ms * 1e6);
      while (monoNs() < until) lcm_handle_timeout(lcm, 1);
    }
    if (d.drop) {
      ++lost;
      return;
    }
    if (d.reorder && mode == "realtime" && held_message.empty()) {
      ++reordered;
      held_message.assign(buf.begin(), buf.begin() + n);
      return;
    }
    sendState(buf.data(), n);
    if (!held_message.empty()) {  // the older state arrives after the newer one
      sendState(held_message.data(), static_cast<int>(held_message.size()));
      held_message.clear();
    }
    if (d.duplicate) {
      ++duplicated;
      sendState(buf.data(), n);
    }
  };
  auto publishTruth = [&](std::int64_t seq) {
    biped_lcm::plant_truth_t t{};
    t.seq = seq;
    t.utime = static_cast<std::int64_t>(std::llround(plant.time() * 1e6));
    t.sim_time = plant.time();
    t.payload_kg = plant.currentPayload();
    t.fell = plant.failure().failed;
    t.fall_reason = t.fell ? fallCode(plant.failure().reason) : biped_lcm::plant_truth_t::FALL_NONE;
    t.stance_leg = static_cast<std::int8_t>(plant.stance());
    t.steps_completed = plant.stepsCompleted();
    const Vec2<double> hip = plant.hipPosition();
    t.hip_position[0] = hip[0];
    t.hip_position[1] = hip[1];
    for (Leg leg : {kLeftLeg, kRightLeg}) {
      const Vec2<double> f = plant.contactForce(leg);
      t.contact_force[2 * leg] = f[0];
      t.contact_force[2 * leg + 1] = f[1];
    }
    // What the firmware's estimation must recover, to score it against (robot_sensors.h).
    const SensedState exact = plant.sense();
    for (int j = 0; j < kNumPhysicalJoints; ++j) {
      t.joint_position[j] = exact.joint_position[j];
      t.joint_velocity[j] = exact.joint_velocity[j];
    }
    t.torso_pitch = exact.torso_pitch;
    t.torso_pitch_rate = exact.torso_pitch_rate;
    t.gyro_bias = robot_sensors.gyroBias();
    t.accel_bias[0] = robot_sensors.accelBias()[0];
    t.accel_bias[1] = robot_sensors.accelBias()[1];
    t.imu_mounting_offset = robot_sensors.imuOffset();
    t.foot_contact[0] = exact.foot_contact[0];
    t.foot_contact[1] = exact.foot_contact[1];
    const int n = t.encode(buf.data(), 0, static_cast<int>(buf.size()));
    lcm_publish(lcm, truth_ch.c_str(), buf.data(), static_cast<unsigned>(n));
  };

  const auto wall_start = std::chrono::steady_clock::now();
  const int max_steps = static_cast<int>(steps);
  std::int64_t seq = 0, stale_ticks = 0, republished = 0, longest_wait_ns = 0;
  bool firmware_lost = false;
  std::string lost_reason;
  const std::int64_t period_ns = static_cast<std::int64_t>(control_dt * 1e9);
  std::int64_t next = monoNs();
  while (g_running && plant.stepsCompleted() < max_steps && !plant.failure().failed &&
         (duration <= 0 || plant.time() < duration)) {
    ++seq;
    publishState(seq);
    MotorCommand cmd{};
    if (mode == "lockstep") {
      // With faults injected, a state may never be answered (lost, or dropped as invalid): after
      // --unanswered-ms the plant goes on with the last command, and counts it.
      const double wait_s = faults_on ? unanswered_ms * 1e-3 : timeout;
      const std::int64_t wait_start = monoNs(), give_up = wait_start + static_cast<std::int64_t>(wait_s * 1e9);
      std::int64_t resend_at = wait_start + static_cast<std::int64_t>(republish_ms * 1e6);
      while (g_running && !(inbox.have_command && inbox.command.state_seq == seq) && monoNs() < give_up) {
        lcm_handle_timeout(lcm, 1);
        // A firmware that was restarted never saw the state we published: send it again (the
        // same bytes, same seq; a live firmware drops the copy as a repeated seq).
        if (!faults_on && monoNs() >= resend_at && state_len > 0) {
          sendState(buf.data(), state_len);
          ++republished;
          resend_at += static_cast<std::int64_t>(republish_ms * 1e6);
        }
      }
      longest_wait_ns = std::max(longest_wait_ns, monoNs() - wait_start);
      if (faults_on && !(inbox.have_command && inbox.command.state_seq == seq)) {
        ++unanswered;
      } else if (!(inbox.have_command && inbox.command.state_seq == seq)) {
        firmware_lost = g_running;
        lost_reason = "no command for state " + std::to_string(seq) + " within " + std::to_string(timeout) + " s";
        break;
      }
    } else {
      while (lcm_handle_timeout(lcm, 0) > 0) {
      }
    }
    const bool fresh = inbox.have_command && (mode == "lockstep" || monoNs() - inbox.command_ns <= 10000000LL);
    if (fresh) {
      for (int j = 0; j < kNumPhysicalJoints; ++j) cmd.torque[j] = inbox.command.torque[j];
      current_controller = inbox.command.controller_index;
    } else if (inbox.have_command) {
      ++stale_ticks;  // older than 10 ms: zero torque
    }
    plant.advanceHeld(cmd, control_dt);
    publishTruth(seq);
    if (mode == "realtime") {
      next += period_ns;
      timespec ts{static_cast<time_t>(next / 1000000000LL), static_cast<long>(next % 1000000000LL)};
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    }
  }
  publishTruth(++seq);
  for (int i = 0; i < 20; ++i) lcm_handle_timeout(lcm, 5);  // the last supervisor status
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  const auto& records = plant.steps();
  if (!args.has("quiet"))
    for (std::size_t k = 0; k < records.size(); ++k) {
      const auto it = inbox.p_hat_by_step.find(static_cast<int>(k) + 1);
      std::printf("step %zu: controller %d, payload %.0f g, p_hat %s, energy %.2f J, %.3f m in %.3f s\n", k + 1,
                  step_controller[k], records[k].payload_kg * 1000,
                  it == inbox.p_hat_by_step.end() ? "-" : (std::to_string(static_cast<int>(std::lround(it->second * 1000))) + " g").c_str(),
                  records[k].energy_J, records[k].length_m, records[k].duration_s);
    }
  std::printf("sil-plant: %d/%d steps on ODE (%s), payload %s kg, %s, %.1f s simulated in %.1f s wall (%.1fx real time)%s\n",
              plant.stepsCompleted(), max_steps, mode.c_str(), schedule.describe().c_str(),
              plant.failure().failed ? ("FELL: " + plant.failure().reason).c_str() : "no fall", plant.time(), wall,
              plant.time() / wall, firmware_lost ? (", FIRMWARE LOST: " + lost_reason).c_str() : "");
  if (republished > 0)
    std::printf("sil-plant: waited up to %.2f s for a command; re-sent the waiting state %lld time(s) (firmware restarted?)\n",
                static_cast<double>(longest_wait_ns) * 1e-9, static_cast<long long>(republished));
  if (args.has("json")) {
    std::ofstream o(args.string("json"));
    o << "{\n  \"plant\": \"ode\",\n  \"transport\": \"lcm\",\n  \"robot\": " << sim::robotProfileJson(robot)
      << ",\n  \"mode\": " << json::quoted(mode)
      << ",\n  \"payload_kg\": " << json::number(schedule.massAtStep(0)) << ",\n  \"payload_schedule\": "
      << json::quoted(schedule.describe()) << ",\n  \"steps_requested\": " << max_steps << ",\n  \"steps_completed\": "
      << plant.stepsCompleted() << ",\n  \"fell\": " << (plant.failure().failed ? "true" : "false") << ",\n  \"fall_reason\": "
      << (plant.failure().failed ? json::quoted(plant.failure().reason) : "null") << ",\n  \"firmware_lost\": "
      << (firmware_lost ? json::quoted(lost_reason) : "null") << ",\n  \"commands_received\": " << inbox.commands
      << ",\n  \"bad_commands\": " << inbox.bad_commands << ",\n  \"stale_command_ticks\": " << stale_ticks
      << ",\n  \"states_republished\": " << republished << ",\n  \"longest_command_wait_s\": " << json::number(static_cast<double>(longest_wait_ns) * 1e-9)
      << ",\n  \"step_records_kept\": " << records.size() << ",\n  \"states_sent\": " << states_sent
      << ",\n  \"faults\": {\"faulted_ticks\": " << faulted_ticks << ", \"lost\": " << lost << ", \"duplicated\": " << duplicated
      << ", \"reordered\": " << reordered << ", \"delayed\": " << delayed << ", \"unanswered\": " << unanswered << "}"
      << ",\n  \"sim_seconds\": " << json::number(plant.time()) << ",\n  \"wall_seconds\": " << json::number(wall)
      << ",\n  \"steps\": [\n";
    for (std::size_t k = 0; k < records.size(); ++k) {
      const sim::StepRecord& r = records[k];
      const int c = step_controller[k];
      const auto it = inbox.p_hat_by_step.find(static_cast<int>(k) + 1);
      o << "    {\"k\": " << r.k << ", \"controller_index\": " << c << ", \"controller_payload_kg\": "
        << json::number(gains::kGaits[c].nominal_payload_kg) << ", \"payload_kg\": " << json::number(r.payload_kg)
        << ", \"energy_J\": " << json::number(r.energy_J) << ", \"duration_s\": " << json::number(r.duration_s)
        << ", \"length_m\": " << json::number(r.length_m) << ", \"min_normal_force_N\": " << json::number(r.min_normal_force_N)
        << ", \"max_friction_ratio\": " << json::number(r.max_friction_ratio) << ", \"max_abs_torque_Nm\": "
        << json::number(r.max_abs_torque_Nm) << ", \"min_swing_clearance_m\": " << json::number(r.min_swing_clearance_m);
      if (it != inbox.p_hat_by_step.end()) o << ", \"p_hat_kg\": " << json::number(it->second);
      o << "}" << (k + 1 < records.size() ? ",\n" : "\n");
    }
    o << "  ]\n}\n";
  }
  lcm_destroy(lcm);
  if (firmware_lost) return 5;
  return plant.failure().failed ? 3 : (plant.stepsCompleted() >= max_steps ? 0 : 1);
}
