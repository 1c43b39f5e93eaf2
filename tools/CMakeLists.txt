add_library(tools_common INTERFACE)
target_include_directories(tools_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/firmware
                                                   ${CMAKE_SOURCE_DIR}/sil)
target_link_libraries(tools_common INTERFACE biped_model)

add_library(urdf_writer STATIC urdf/urdf_writer.cpp)
target_link_libraries(urdf_writer PUBLIC tools_common PRIVATE project_warnings)

add_executable(export-urdf urdf/export_urdf_main.cpp)
target_link_libraries(export-urdf PRIVATE urdf_writer project_warnings)

add_executable(model-eval model/model_eval_main.cpp)
target_link_libraries(model-eval PRIVATE tools_common project_warnings)

# The Ceres design tools run on the machine that designs: a cross build has no Ceres.
if(NOT CMAKE_CROSSCOMPILING)
  add_library(hzd_design STATIC hzd/gait_design.cpp hzd/closed_loop_check.cpp hzd/gait_table.cpp)
  target_link_libraries(hzd_design PUBLIC tools_common reference_plant biped_control Ceres::ceres
                        PRIVATE nlohmann_json::nlohmann_json project_warnings)

  add_executable(hzd-design hzd/hzd_design_main.cpp)
  target_link_libraries(hzd-design PRIVATE hzd_design project_warnings)

  add_executable(gain-library-header hzd/gain_library_header_main.cpp)
  target_link_libraries(gain-library-header PRIVATE hzd_design project_warnings)

  # speed-check: the closed loop of the gaits the firmware blends between the speed library's rows.
  add_executable(speed-check hzd/speed_check_main.cpp)
  target_link_libraries(speed-check PRIVATE hzd_design gain_library Threads::Threads project_warnings)
endif()

add_library(walk_session STATIC walk/walk_session.cpp)
target_link_libraries(walk_session PUBLIC tools_common reference_plant ode_plant sil_sensors step_report biped_control robot_file PRIVATE project_warnings)

# commission: identifies a robot from walks with known loads and writes its robot file.
add_library(commissioning STATIC commissioning/inertial_fit.cpp commissioning/commissioning.cpp
                                 commissioning/commission_from_logs.cpp)
target_include_directories(commissioning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(commissioning PUBLIC walk_session gain_library robot_file replay_core PRIVATE project_warnings)
add_executable(commission commissioning/commission_main.cpp)
target_link_libraries(commission PRIVATE commissioning walk_session gain_library project_warnings)

add_executable(walk walk/walk_main.cpp)
target_link_libraries(walk PRIVATE walk_session gain_library project_warnings)

add_executable(cross-mass walk/cross_mass_main.cpp)
target_link_libraries(cross-mass PRIVATE walk_session gain_library Threads::Threads project_warnings)

add_executable(campaign walk/campaign_main.cpp)
target_link_libraries(campaign PRIVATE walk_session gain_library Threads::Threads project_warnings)

add_executable(lcm-log-csv log/lcm_log_csv_main.cpp)
target_link_libraries(lcm-log-csv PRIVATE lcmtypes_cpp project_warnings)
target_include_directories(lcm-log-csv PRIVATE ${CMAKE_SOURCE_DIR}/firmware)

add_executable(lcm-record log/lcm_record_main.cpp)
target_link_libraries(lcm-record PRIVATE lcmtypes_cpp project_warnings)
target_include_directories(lcm-record PRIVATE ${CMAKE_SOURCE_DIR}/firmware)

# replay: the firmware's core on a log's recorded inputs, checked bit for bit (tools/replay).
add_library(replay_core STATIC log/replay_engine.cpp log/replay_log.cpp log/replay_compare.cpp log/replay_report.cpp
                        log/replay_setup.cpp log/lcm_log_reader.cpp)
target_include_directories(replay_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(replay_core PUBLIC tools_common firmware_app gain_library nlohmann_json::nlohmann_json
                                  PRIVATE project_warnings)
add_executable(replay log/replay_main.cpp)
target_link_libraries(replay PRIVATE replay_core project_warnings)

# The operator's tools: arm/disarm a running firmware (signed), and make or rotate the key file.
add_executable(firmware-arm operator/arm_main.cpp)
target_link_libraries(firmware-arm PRIVATE tools_common lcmtypes_cpp message_auth project_warnings)
add_executable(firmware-walk operator/walk_command_main.cpp)
target_link_libraries(firmware-walk PRIVATE tools_common lcmtypes_cpp message_auth project_warnings)

add_executable(firmware-keygen operator/keygen_main.cpp)
target_link_libraries(firmware-keygen PRIVATE message_auth project_warnings)
