# The robot model: header-only, fixed-size Eigen, templated on the scalar.
add_library(biped_model INTERFACE)
target_include_directories(biped_model INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(biped_model INTERFACE Eigen3::Eigen)

# Control law, stance bookkeeping, state estimation, supervisor, and the walking tick that
# composes them (double, static memory, no heap in the loop).
add_library(biped_control STATIC
  control/hzd_control_law.cpp
  control/stance_tracker.cpp
  estimation/state_estimator.cpp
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
add_library(robot_file STATIC app/robot_file.cpp)
target_include_directories(robot_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(robot_file PUBLIC biped_control PRIVATE project_warnings)

# Operator keys and signed commands (libsodium's crypto_auth): the firmware checks, the operator
# tools sign (docs/safety.md, "Signed operator commands").
add_library(message_auth STATIC common/operator_key.cpp common/message_auth.cpp)
target_include_directories(message_auth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(message_auth PUBLIC PkgConfig::SODIUM PRIVATE project_warnings)

# The firmware process: LCM I/O, validation, safe mode, the timed loop.
add_library(firmware_app STATIC
  app/input_validator.cpp
  app/firmware_core.cpp
  app/core_messages.cpp
  app/firmware_options.cpp
  app/trip_monitor.cpp
  app/telemetry.cpp
  app/loop_timing.cpp
  app/lcm_io.cpp
  app/command_sender.cpp
  app/firmware_loop.cpp
  app/realtime_setup.cpp
  app/stack_watermark.cpp)
target_include_directories(firmware_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(firmware_app PUBLIC biped_control robot_file lcmtypes_cpp message_auth Threads::Threads PRIVATE project_warnings)

add_executable(firmware app/firmware_main.cpp)
target_link_libraries(firmware PRIVATE firmware_app gain_library project_warnings)

# firmware-arm: sends arm/disarm requests to a running firmware (docs/safety.md).
add_executable(firmware-arm app/arm_main.cpp)
target_include_directories(firmware-arm PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(firmware-arm PRIVATE lcmtypes_cpp message_auth project_warnings)

# firmware-keygen: makes the operator's key file (mode 0600), or adds a key to it for a rotation.
add_executable(firmware-keygen app/keygen_main.cpp)
target_link_libraries(firmware-keygen PRIVATE message_auth project_warnings)
