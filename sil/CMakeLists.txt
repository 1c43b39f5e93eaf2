# Software-in-the-loop plants (the plant interface lives here, plant_interface.h).
add_subdirectory(ode)

# What every plant shares: the plant interface, payload schedules, the robot profiles and the
# sensor models (sensors/).
add_library(sil_common STATIC payload_schedule.cpp robot_profile.cpp sensors/robot_sensors.cpp)
target_include_directories(sil_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/firmware)
target_link_libraries(sil_common PUBLIC biped_model PRIVATE project_warnings)

# The per-step report every walk writes (walk, campaign, sil-plant): one writer of its JSON.
add_library(step_report STATIC step_report.cpp step_report_json.cpp)
target_include_directories(step_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/firmware)
target_link_libraries(step_report PUBLIC biped_control PRIVATE project_warnings)

add_executable(sil-plant sil_plant_main.cpp plant_cli.cpp plant_bus.cpp plant_publisher.cpp plant_tick_loop.cpp
                         plant_report.cpp)
target_link_libraries(sil-plant PRIVATE ode_plant sil_common step_report lcmtypes_cpp gain_library message_auth project_warnings)
