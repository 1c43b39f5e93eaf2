// What sil-plant puts on the bus each tick: the sensed state (through the robot's sensors, the
// injected sensor faults and the injected transport faults: loss, duplication, reordering, delay
// spikes) and the plant's truth (PLANT_TRUTH: what the firmware's estimation must recover).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "transport/message_auth.h"
#include "ode/ode_plant.h"
#include "plant_bus.h"
#include "plant_cli.h"
#include "sensor_faults.h"
#include "sensors/robot_sensors.h"

namespace biped::sim {

struct PublishCounts {
  std::int64_t states_sent = 0;  // every state message put on the bus (copies and re-sends too)
  std::int64_t state_publish_failures = 0;  // of those, the ones LCM failed to send
  std::int64_t truth_publish_failures = 0;
  std::int64_t faulted_ticks = 0, lost = 0, duplicated = 0, reordered = 0, delayed = 0;
};

class PlantPublisher {
 public:
  PlantPublisher(const SilPlantOptions& options, const OdePlant& plant, PlantBus& bus);

  // The state of this tick as the robot's sensors see it, with the faults injected.
  void publishState(std::int64_t seq);
  // The last state again, the same bytes (lockstep: a restarted firmware never saw it).
  bool resendState();
  // PLANT_TRUTH, unless --no-truth.
  void publishTruth(std::int64_t seq);

  const PublishCounts& counts() const { return counts_; }

 private:
  void send(const std::uint8_t* data, int len);

  const OdePlant& plant_;
  PlantBus& bus_;
  bool realtime_;
  bool publish_truth_;
  RobotSensors robot_sensors_;
  SensorFaults sensor_faults_;  // fault injection, on top of the profile's sensors
  TransportFaults transport_faults_;
  std::vector<std::uint8_t> buf_ = std::vector<std::uint8_t>(4096);
  std::vector<std::uint8_t> truth_buf_ = std::vector<std::uint8_t>(4096);
  int state_len_ = 0;  // the last state as published (in buf_), for a re-send
  std::vector<std::uint8_t> held_message_;  // a state held back to be sent after the next one
  PublishCounts counts_;
  bool sign_ = false;      // --key-file: every state signed (common/message_auth.h)
  PreparedKey key_;
  std::string state_channel_;
  std::int64_t last_auth_us_ = 0;
};

// The sender id of the robot's state publisher in its states' signatures.
inline constexpr std::int32_t kStateSenderId = 1000;

}  // namespace biped::sim
