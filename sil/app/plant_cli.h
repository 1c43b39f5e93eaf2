// sil-plant's command line: every option in one struct, parsed and checked in one place.
#pragma once

#include <string>

#include "transport/operator_key.h"
#include "ode/ode_plant_options.h"
#include "payload_schedule.h"
#include "robot_profile.h"
#include "sensor_faults.h"

namespace biped::sim {

struct SilPlantOptions {
  std::string lcm_url;
  std::string channel_prefix;
  RobotProfile robot;         // the robot as it is (--robot and its options)
  OdePlantOptions plant;      // time step, friction, truth errors, disturbances, step records kept
  plant::PayloadSchedule payload{0.0};
  bool realtime = false;      // --mode realtime (else lockstep)
  int steps = 30;
  double duration_s = 0.0;    // 0: until the steps are walked
  int controller = 0;         // start on this library controller's limit cycle
  double command_timeout_s = 2.0;
  double command_stale_ms = 10.0;  // real time: zero torque on a command answering an older state
  double control_dt_s = 1e-3;
  SensorFaultOptions sensor_faults;
  TransportFaultOptions transport_faults;
  double unanswered_ms = 2.0;
  double republish_ms = 100.0;
  int keep_steps = 0;         // per-step records kept (0: all)
  std::string json_path;      // empty: no JSON report
  bool quiet = false;
  // PLANT_TRUTH each tick. Only a log or a harness reads it (the firmware never does), so a run
  // without one skips it: one send and a delivery to every socket on the bus fewer a tick.
  bool publish_truth = true;
  // --key-file: the robot's key; every state is then signed with its newest key (count 0: unsigned).
  OperatorKeyRing state_keys;

  // Any fault or disturbance that can leave a state unanswered (lockstep then advances on the last
  // command after unanswered_ms instead of giving up).
  bool faultsOn() const;
};

// Parses argv into `out`. Returns -1 to go on, or the exit code to return at once: 0 after
// --help (printed to stdout), 2 on bad input (the message on stderr).
int parseSilPlantOptions(int argc, char** argv, SilPlantOptions& out);

}  // namespace biped::sim
