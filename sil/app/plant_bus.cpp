#include "plant_bus.h"

#include <time.h>

#include <cmath>

#include "biped_lcm/supervisor_status_t.hpp"
#include "channels.h"
#include "transport/lcm_bus.h"

namespace biped::sim {

namespace {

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
  ++in->commands;
}

void onStatus(const lcm_recv_buf_t* rbuf, const char*, void* user) {
  auto* in = static_cast<Inbox*>(user);
  biped_lcm::supervisor_status_t s{};
  if (s.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) return;
  if (s.candidate_count <= 0 || (in->keep_steps > 0 && s.step > in->keep_steps)) return;
  StepWindow w;
  w.p_hat_kg = s.p_hat_kg;
  w.at_edge = s.at_edge;
  for (int i = 0; i < 9; ++i)
    if (s.best_candidates_kg[i] >= 0.0) {
      w.candidates_kg.push_back(s.best_candidates_kg[i]);
      w.monitoring.push_back(s.best_monitoring[i]);
    }
  in->window_by_step[s.step] = w;
}

}  // namespace

std::int64_t monoNs() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

PlantBus::~PlantBus() {
  if (lcm_ != nullptr) lcm_destroy(lcm_);
}

bool PlantBus::open(const std::string& url, const std::string& prefix, int keep_steps, std::string& error) {
  lcm_ = openLcmBus(url.c_str());
  if (lcm_ == nullptr) {
    error = "cannot open LCM at '" + url + "'";
    return false;
  }
  inbox_.keep_steps = keep_steps;
  state_channel_ = prefix + channels::kState;
  truth_channel_ = prefix + channels::kPlantTruth;
  lcm_subscribe(lcm_, (prefix + channels::kCommand).c_str(), onCommand, &inbox_);
  lcm_subscribe(lcm_, (prefix + channels::kSupervisorStatus).c_str(), onStatus, &inbox_);
  return true;
}

bool PlantBus::publishState(const std::uint8_t* data, int len) {
  return lcm_publish(lcm_, state_channel_.c_str(), data, static_cast<unsigned>(len)) == 0;
}

bool PlantBus::publishTruth(const std::uint8_t* data, int len) {
  return lcm_publish(lcm_, truth_channel_.c_str(), data, static_cast<unsigned>(len)) == 0;
}

}  // namespace biped::sim
