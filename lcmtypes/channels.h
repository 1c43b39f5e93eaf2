// LCM channel names: the one place they are defined (see docs/messages.md). A run-wide prefix
// (--channel-prefix) keeps several robots or runs apart on one bus.
#pragma once

namespace biped::channels {

inline constexpr const char* kState = "STATE";                         // robot_state_t, plant -> firmware
inline constexpr const char* kCommand = "COMMAND";                     // motor_command_t, firmware -> plant
inline constexpr const char* kPlantTruth = "PLANT_TRUTH";              // plant_truth_t, plant -> harness only
inline constexpr const char* kSupervisorStatus = "SUPERVISOR_STATUS";  // supervisor_status_t
inline constexpr const char* kLoopTiming = "LOOP_TIMING";              // loop_timing_t
inline constexpr const char* kArm = "ARM";                             // arm_command_t, operator -> firmware
inline constexpr const char* kWalkCommand = "WALK_COMMAND";            // walk_command_t, operator -> firmware
inline constexpr const char* kStepDecision = "STEP_DECISION";          // step_decision_t, firmware -> harness
inline constexpr const char* kTickInput = "TICK_INPUT";                // tick_inputs_t, firmware -> replay
inline constexpr const char* kFirmwareConfig = "FIRMWARE_CONFIG";      // firmware_config_t, firmware -> replay

// Default bus: multicast that never leaves the host.
inline constexpr const char* kDefaultUrl = "udpm://239.255.76.67:7667?ttl=0";

}  // namespace biped::channels
