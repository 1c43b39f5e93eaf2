// lcm-log-csv: turns an LCM log of a run into one CSV per channel (see --help).
#include <lcm/eventlog.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "biped_lcm/loop_timing_t.hpp"
#include "biped_lcm/motor_command_t.hpp"
#include "biped_lcm/plant_truth_t.hpp"
#include "biped_lcm/robot_state_t.hpp"
#include "biped_lcm/step_decision_t.hpp"
#include "biped_lcm/supervisor_status_t.hpp"
#include "biped_lcm/tick_inputs_t.hpp"
#include "channels.h"
#include "common/write_file.h"

namespace {

template <typename T, std::size_t N>
void row(std::ostream& o, const T (&a)[N]) {
  for (std::size_t i = 0; i < N; ++i) o << ',' << +a[i];
}

bool writeRow(const std::string& name, const void* data, int size, std::ostream& o, bool header) {
  using namespace biped_lcm;
  if (name == biped::channels::kState) {
    robot_state_t m{};
    if (m.decode(data, 0, size) < 0) return false;
    if (header)
      o << "seq,utime,q_lhip,q_lknee,q_rhip,q_rknee,q_shoulder,q_elbow,has_joint_velocity,qd_lhip,qd_lknee,qd_rhip,qd_"
           "rknee,qd_shoulder,qd_elbow,imu_pitch,gyro_pitch_rate,accel_x,accel_z,contact_left,contact_right\n";
    o << m.seq << ',' << m.utime;
    row(o, m.joint_position);
    o << ',' << +m.has_joint_velocity;
    row(o, m.joint_velocity);
    o << ',' << m.imu_pitch << ',' << m.gyro_pitch_rate;
    row(o, m.accel);
    o << ',' << +m.foot_contact[0] << ',' << +m.foot_contact[1] << '\n';
  } else if (name == biped::channels::kCommand) {
    motor_command_t m{};
    if (m.decode(data, 0, size) < 0) return false;
    if (header) o << "seq,utime,state_seq,u_lhip,u_lknee,u_rhip,u_rknee,u_shoulder,u_elbow,mode,controller\n";
    o << m.seq << ',' << m.utime << ',' << m.state_seq;
    row(o, m.torque);
    o << ',' << +m.mode << ',' << +m.controller_index << '\n';
  } else if (name == biped::channels::kPlantTruth) {
    plant_truth_t m{};
    if (m.decode(data, 0, size) < 0) return false;
    if (header)
      o << "seq,utime,sim_time,payload_kg,fell,fall_reason,stance_leg,steps_completed,hip_x,hip_z,f_left_x,f_left_z,f_"
           "right_x,f_right_z,"
           "q_lhip,q_lknee,q_rhip,q_rknee,q_shoulder,q_elbow,qd_lhip,qd_lknee,qd_rhip,qd_rknee,qd_shoulder,qd_elbow,"
           "torso_pitch,torso_pitch_rate,gyro_bias,accel_bias_x,accel_bias_z,imu_mounting_offset,contact_left,contact_"
           "right\n";
    o << m.seq << ',' << m.utime << ',' << m.sim_time << ',' << m.payload_kg << ',' << +m.fell << ',' << +m.fall_reason
      << ',' << +m.stance_leg << ',' << m.steps_completed;
    row(o, m.hip_position);
    row(o, m.contact_force);
    row(o, m.joint_position);
    row(o, m.joint_velocity);
    o << ',' << m.torso_pitch << ',' << m.torso_pitch_rate << ',' << m.gyro_bias;
    row(o, m.accel_bias);
    o << ',' << m.imu_mounting_offset << ',' << +m.foot_contact[0] << ',' << +m.foot_contact[1] << '\n';
  } else if (name == biped::channels::kSupervisorStatus) {
    supervisor_status_t m{};
    if (m.decode(data, 0, size) < 0) return false;
    if (header)
      o << "seq,utime,step,mode,safe_mode,window_closed,at_edge,active_controller,next_controller,p_hat_kg,restarts,"
           "candidate_count,best_kg,best_monitoring\n";
    o << m.seq << ',' << m.utime << ',' << m.step << ',' << +m.mode << ',' << +m.safe_mode << ',' << +m.window_closed
      << ',' << +m.at_edge << ',' << +m.active_controller << ',' << +m.next_controller << ',' << m.p_hat_kg << ','
      << m.restarts << ',' << m.candidate_count << ',' << m.best_candidates_kg[0] << ',' << m.best_monitoring[0]
      << '\n';
  } else if (name == biped::channels::kLoopTiming) {
    loop_timing_t m{};
    if (m.decode(data, 0, size) < 0) return false;
    if (header)
      o << "seq,utime,rate_hz,ticks,missed,lat_min_us,lat_avg_us,lat_max_us,exec_min_us,exec_avg_us,exec_max_us,valid_"
           "states,drops_total,safe_mode,safe_entries\n";
    std::int64_t drops = 0;
    for (auto d : m.drops) drops += d;
    o << m.seq << ',' << m.utime << ',' << m.rate_hz << ',' << m.ticks << ',' << m.missed_deadlines;
    row(o, m.wakeup_latency_us);
    row(o, m.exec_time_us);
    o << ',' << m.valid_states << ',' << drops << ',' << +m.safe_mode << ',' << m.safe_mode_entries << '\n';
  } else if (name == biped::channels::kStepDecision) {
    step_decision_t m{};
    if (m.decode(data, 0, size) < 0) return false;
    if (header)
      o << "seq,utime,sensor_time_s,step,mode,window_closed,candidate_count,p_hat_kg,previous_controller,chosen_"
           "controller,restarts,best_kg,best_monitoring\n";
    o << m.seq << ',' << m.utime << ',' << m.sensor_time_s << ',' << m.step << ',' << +m.mode << ',' << +m.window_closed
      << ',' << m.candidate_count << ',' << m.p_hat_kg << ',' << +m.previous_controller << ',' << +m.chosen_controller
      << ',' << m.restarts << ',' << m.candidates_kg[0] << ',' << m.monitoring[0] << '\n';
  } else if (name == biped::channels::kTickInput) {
    tick_inputs_t m{};
    if (m.decode(data, 0, size) < 0 || m.count < 0 || m.count > tick_inputs_t::MAX_TICKS) return false;
    if (header)
      o << "seq,now_ns,state_seq,state_utime,state_received_ns,states_received,arm_requests,disarm_requests,fault\n";
    for (int i = 0; i < m.count; ++i) {
      const tick_input_t& t = m.ticks[i];
      o << t.seq << ',' << t.now_ns << ',' << t.state_seq << ',' << t.state_utime << ',' << t.state_received_ns << ','
        << t.states_received << ',' << t.arm_requests << ',' << t.disarm_requests << ',' << +t.fault << '\n';
    }
  } else {
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4 || std::string(argv[1]) == "--help") {
    std::cout << "Usage: lcm-log-csv LOGFILE OUTDIR [CHANNEL_PREFIX]\n"
                 "Writes OUTDIR/<CHANNEL>.csv for every project channel in an lcm-logger log (OUTDIR is created).\n"
                 "Exit codes: 0 written, 1 a file could not be written, 2 usage or unreadable log.\n";
    return argc >= 2 && std::string(argv[1]) == "--help" ? 0 : 2;
  }
  const std::string prefix = argc > 3 ? argv[3] : "";
  const std::string out_dir = argv[2];
  lcm_eventlog_t* log = lcm_eventlog_create(argv[1], "r");
  if (log == nullptr) {
    std::cerr << "lcm-log-csv: cannot read " << argv[1] << "\n";
    return 2;
  }
  std::string error;
  if (!biped::makeParentFolders(out_dir + "/x.csv", error)) {
    std::cerr << "lcm-log-csv: " << error << "\n";
    lcm_eventlog_destroy(log);
    return 1;
  }
  std::map<std::string, std::ofstream> files;
  std::map<std::string, long> counts;
  long skipped = 0;
  bool failed = false;
  for (lcm_eventlog_event_t* e = lcm_eventlog_read_next_event(log); e != nullptr && !failed;
       e = lcm_eventlog_read_next_event(log)) {
    std::string channel(e->channel, static_cast<std::size_t>(e->channellen));
    const std::string name = channel.rfind(prefix, 0) == 0 ? channel.substr(prefix.size()) : channel;
    std::ostringstream row;
    const bool first = files.count(channel) == 0;
    if (writeRow(name, e->data, static_cast<int>(e->datalen), row, first)) {
      auto it = files.find(channel);
      if (it == files.end()) {
        it = files.emplace(channel, std::ofstream()).first;
        std::string path = out_dir;
        path += "/";
        path += channel;
        path += ".csv";
        failed = !biped::openForWriting(it->second, path, error);
      }
      if (!failed && !(it->second << row.str())) {
        failed = true;
        error = "writing ";
        error += out_dir;
        error += "/";
        error += channel;
        error += ".csv failed";
      }
      const std::string text = row.str();
      counts[channel] += std::count(text.begin(), text.end(), '\n') - (first ? 1 : 0);
    } else {
      ++skipped;
    }
    lcm_eventlog_free_event(e);
  }
  lcm_eventlog_destroy(log);
  for (auto& [c, f] : files) {
    std::string path = out_dir;
    path += "/";
    path += c;
    path += ".csv";
    if (!failed && !biped::finishWriting(f, path, error)) failed = true;
  }
  if (failed) {
    std::cerr << "lcm-log-csv: " << error << "\n";
    return 1;
  }
  for (const auto& [c, n] : counts)
    if (n > 0) std::cout << "lcm-log-csv: " << c << ": " << n << " rows in " << out_dir << "/" << c << ".csv\n";
  if (skipped) std::cout << "lcm-log-csv: " << skipped << " messages of unknown channels or types skipped\n";
  return 0;
}
