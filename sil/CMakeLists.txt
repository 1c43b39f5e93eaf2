# Software-in-the-loop plants. This folder holds what every plant shares; the plants are in
# reference/ (the exact hybrid model) and ode/ (the rigid-body plant), the sensor models in
# sensors/, and the sil-plant process in app/.

# The plant interface, payload schedules and failure limits: all a plant needs to be one.
add_library(sil_interface STATIC payload_schedule.cpp)
target_include_directories(sil_interface PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/firmware)
target_link_libraries(sil_interface PUBLIC biped_model PRIVATE project_warnings)

add_subdirectory(ode)

# The robot profiles (ideal, realistic, harsh) and the sensor models they configure.
add_library(sil_sensors STATIC robot_profile.cpp sensors/robot_sensors.cpp)
target_link_libraries(sil_sensors PUBLIC sil_interface PRIVATE project_warnings)

# The reference plant: the exact hybrid model, no sensor models (the Ceres design tools link it).
add_library(reference_plant STATIC reference/reference_plant.cpp)
target_link_libraries(reference_plant PUBLIC sil_interface biped_control PRIVATE project_warnings)

# The per-step report every walk writes (walk, campaign, sil-plant): one writer of its JSON.
add_library(step_report STATIC step_report.cpp step_report_json.cpp)
target_include_directories(step_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/firmware)
target_link_libraries(step_report PUBLIC biped_control PRIVATE project_warnings)

# The sil-plant process: the ODE plant on the bus.
add_executable(sil-plant app/sil_plant_main.cpp app/plant_cli.cpp app/plant_bus.cpp app/plant_publisher.cpp
                         app/plant_tick_loop.cpp app/plant_report.cpp)
target_link_libraries(sil-plant PRIVATE ode_plant sil_sensors step_report lcmtypes_cpp gain_library message_auth project_warnings)
