# The robot model: header-only, fixed-size Eigen, templated on the scalar.
add_library(biped_model INTERFACE)
target_include_directories(biped_model INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(biped_model INTERFACE Eigen3::Eigen)

# The floors a tick runs through: state estimation (with touchdown detection), the control law,
# the supervisor, and the walking tick that composes them (double, static memory, no heap in the
# loop). The floors and their include order: test/layering/check_layering.sh.
add_library(biped_control STATIC
  estimation/stance_tracker.cpp
  estimation/state_estimator.cpp
  control/hzd_control_law.cpp
  supervisor/estimator_bank.cpp
  supervisor/actuator_fit.cpp
  supervisor/search_strategy.cpp
  supervisor/supervisor.cpp
  walking/walking_controller.cpp)
target_link_libraries(biped_control PUBLIC biped_model PRIVATE project_warnings)

# The generated gait library (gains/, written by tools/make-gain-library), compiled in as constants.
add_library(gain_library INTERFACE)
target_include_directories(gain_library INTERFACE ${CMAKE_SOURCE_DIR}/gains)
target_link_libraries(gain_library INTERFACE biped_model)

# The robot file (what commissioning identified): read once at start-up, before the loop.
add_library(robot_file STATIC commander/robot_file.cpp)
target_include_directories(robot_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(robot_file PUBLIC biped_control PRIVATE project_warnings)

# Operator keys and signed commands (libsodium's crypto_auth): the firmware checks, the operator
# tools sign (docs/safety.md, "Signed operator commands").
add_library(message_auth STATIC transport/operator_key.cpp transport/message_auth.cpp)
target_include_directories(message_auth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(message_auth PUBLIC PkgConfig::SODIUM PRIVATE project_warnings)

# The real-time platform: CPU and memory setup, stack watermark, loop timing (no LCM, no robot).
add_library(firmware_platform STATIC platform/realtime_setup.cpp platform/stack_watermark.cpp platform/loop_timing.cpp)
target_include_directories(firmware_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(firmware_platform PUBLIC Threads::Threads PRIVATE project_warnings)

# The commander (arming, trips, safe mode, input validation) and the transport (LCM I/O, the
# command sender, telemetry), assembled by the process's timed loop (app/).
add_library(firmware_app STATIC
  commander/input_validator.cpp
  commander/firmware_core.cpp
  commander/trip_monitor.cpp
  transport/core_messages.cpp
  transport/telemetry.cpp
  transport/lcm_io.cpp
  transport/command_sender.cpp
  app/firmware_options.cpp
  app/firmware_loop.cpp)
# The exit statistics: the firmware binary, and tests that read them.
add_library(firmware_stats STATIC app/firmware_stats.cpp)
target_link_libraries(firmware_stats PUBLIC firmware_app PRIVATE gain_library project_warnings)
target_include_directories(firmware_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(firmware_app PUBLIC biped_control robot_file firmware_platform lcmtypes_cpp message_auth Threads::Threads PRIVATE gain_library project_warnings)

add_executable(firmware app/firmware_main.cpp)
target_link_libraries(firmware PRIVATE firmware_app firmware_stats gain_library project_warnings)

# The operator tools (firmware-arm, firmware-keygen) are in tools/operator/.
