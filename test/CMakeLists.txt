include(GoogleTest)

add_library(test_support INTERFACE)
target_include_directories(test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/firmware
                                                  ${CMAKE_SOURCE_DIR}/tools)
target_link_libraries(test_support INTERFACE biped_model GTest::gtest_main)

# Replaces malloc/operator new in the binaries that link it, to count allocations.
add_library(allocation_counter STATIC support/allocation_counter.cpp)
target_include_directories(allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(allocation_counter PRIVATE project_warnings)

# project_gtest(<name> <label> sources... [LIBS libs...])
function(project_gtest name label)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE test_support project_warnings ${ARG_LIBS})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

# A GoogleTest binary registered by hand (e.g. to run it through a wrapper).
function(project_gtest_plain name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE test_support project_warnings ${ARG_LIBS})
endfunction()

project_gtest(test_model_dynamics unit model/test_dynamics_consistency.cpp)
project_gtest(test_model_energy unit model/test_energy.cpp)
project_gtest(test_model_impact unit model/test_impact.cpp)
project_gtest(test_model_actuators unit model/test_actuators.cpp)
project_gtest(test_joint_velocity_filter unit estimation/test_joint_velocity_filter.cpp)
project_gtest(test_torso_pitch_filter unit estimation/test_torso_pitch_filter.cpp LIBS gain_library)
project_gtest(test_state_estimator unit estimation/test_state_estimator.cpp LIBS biped_control gain_library)
project_gtest(test_ground_slope unit estimation/test_ground_slope.cpp LIBS biped_control gain_library)
project_gtest(test_arming_estimate unit estimation/test_arming_estimate.cpp LIBS biped_control gain_library)
project_gtest(test_model_payload_bank unit model/test_payload_bank.cpp)
project_gtest(test_model_allocations unit model/test_model_allocations.cpp LIBS allocation_counter)

project_gtest(test_model_eval integration tools/test_model_eval.cpp LIBS tools_common nlohmann_json::nlohmann_json)
target_compile_definitions(test_model_eval PRIVATE MODEL_EVAL_BIN="$<TARGET_FILE:model-eval>")
add_dependencies(test_model_eval model-eval)

find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME urdf_matches_pinocchio
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_urdf_pinocchio.py ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(urdf_matches_pinocchio PROPERTIES LABELS integration)

project_gtest(test_bezier unit control/test_bezier.cpp LIBS biped_control)
project_gtest(test_control_law unit control/test_control_law.cpp LIBS biped_control gain_library allocation_counter)
project_gtest(test_gait_interpolation unit control/test_gait_interpolation.cpp LIBS biped_control gain_library allocation_counter)

if(NOT CMAKE_CROSSCOMPILING) # hzd_design needs Ceres, which a cross build has not
  project_gtest(test_gain_library integration gains/test_gain_library.cpp LIBS hzd_design gain_library)
  target_compile_definitions(test_gain_library PRIVATE GAINS_DIR="${CMAKE_SOURCE_DIR}/gains")
  project_gtest(test_speed_library integration gains/test_speed_library.cpp LIBS hzd_design gain_library)
  target_compile_definitions(test_speed_library PRIVATE GAINS_DIR="${CMAKE_SOURCE_DIR}/gains")
endif()

project_gtest(test_walk integration tools/test_walk.cpp LIBS walk_session gain_library nlohmann_json::nlohmann_json)
target_compile_definitions(test_walk PRIVATE WALK_BIN="$<TARGET_FILE:walk>")
add_dependencies(test_walk walk)
project_gtest(test_walk_speed integration tools/test_walk_speed.cpp LIBS walk_session gain_library)
target_compile_definitions(test_walk_speed PRIVATE WALK_BIN="$<TARGET_FILE:walk>")
add_dependencies(test_walk_speed walk)

# The golden vectors: recorded inputs and the torques and decisions they must give (golden/README.md).
add_subdirectory(golden)

project_gtest(test_estimator_bank unit supervisor/test_estimator_bank.cpp LIBS biped_control gain_library allocation_counter)
project_gtest(test_settled_level unit supervisor/test_settled_level.cpp)
project_gtest(test_supervisor_walks integration supervisor/test_supervisor_walks.cpp LIBS walk_session gain_library)

add_test(NAME layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(layering PROPERTIES LABELS unit)
# The README's layout table and docs/architecture.md's rooms name every source folder, in the layering order.
add_test(NAME docs_layout COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_readme_layout.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(docs_layout PROPERTIES LABELS unit)

project_gtest(test_ode_plant sil sil/test_ode_plant.cpp LIBS ode_plant biped_control gain_library)
project_gtest(test_harsh_plant unit sil/test_harsh_plant.cpp LIBS ode_plant sil_sensors gain_library)
project_gtest(test_state_estimation sil sil/test_state_estimation.cpp LIBS ode_plant sil_sensors biped_control gain_library allocation_counter)
project_gtest(test_startup_pitch sil estimation/test_startup_pitch.cpp LIBS ode_plant sil_sensors biped_control gain_library)
project_gtest(test_touchdown_torque sil sil/test_touchdown_torque.cpp LIBS walk_session sil_sensors gain_library)
project_gtest(test_compliant_touchdown sil sil/test_compliant_touchdown.cpp LIBS walk_session sil_sensors gain_library)
project_gtest(test_gear_compliance sil sil/test_gear_compliance.cpp LIBS walk_session sil_sensors gain_library)
project_gtest(test_motor_encoders unit sil/test_motor_encoders.cpp LIBS ode_plant sil_sensors biped_control gain_library)
project_gtest(test_ode_agreement sil sil/test_ode_agreement.cpp LIBS ode_plant reference_plant biped_control gain_library)
project_gtest(test_plant_disturbances sil sil/test_plant_disturbances.cpp LIBS ode_plant biped_control gain_library)

project_gtest(test_lcm_messages unit firmware/test_lcm_messages.cpp LIBS lcmtypes_cpp)
project_gtest(test_firmware_input unit firmware/test_firmware_input.cpp LIBS firmware_app gain_library)
project_gtest(test_firmware_safety unit firmware/test_firmware_safety.cpp LIBS firmware_app gain_library)
project_gtest(test_command_auth unit firmware/test_command_auth.cpp LIBS firmware_app gain_library allocation_counter)
target_compile_definitions(test_command_auth PRIVATE FIRMWARE_BIN="$<TARGET_FILE:firmware>")
add_dependencies(test_command_auth firmware)
project_gtest(test_firmware_options unit firmware/test_firmware_options.cpp LIBS firmware_app gain_library)
project_gtest(test_stack_watermark unit firmware/test_stack_watermark.cpp LIBS firmware_app)

# Tests that use LCM multicast run inside a private network namespace.
set(NETNS_RUN ${CMAKE_SOURCE_DIR}/tools/netns-run)
project_gtest_plain(test_firmware_loop firmware/test_firmware_loop.cpp LIBS firmware_app ode_plant gain_library allocation_counter)
target_include_directories(test_firmware_loop PRIVATE ${CMAKE_SOURCE_DIR}/sil)
add_test(NAME firmware_timed_loop COMMAND ${NETNS_RUN} $<TARGET_FILE:test_firmware_loop>)
set_tests_properties(firmware_timed_loop PROPERTIES LABELS timing RUN_SERIAL TRUE TIMEOUT 120)
project_gtest_plain(test_command_sender firmware/test_command_sender.cpp LIBS firmware_app gain_library allocation_counter)
add_test(NAME firmware_command_sender COMMAND ${NETNS_RUN} $<TARGET_FILE:test_command_sender>)
set_tests_properties(firmware_command_sender PROPERTIES LABELS integration TIMEOUT 120)
add_test(NAME sil_lockstep_equivalence COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/sil/sil_lockstep_equivalence.sh
                                               ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(sil_lockstep_equivalence PROPERTIES LABELS sil TIMEOUT 300)
add_test(NAME sil_harsh_lockstep COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/sil/sil_harsh_lockstep.sh
                                        ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(sil_harsh_lockstep PROPERTIES LABELS sil TIMEOUT 300)
add_test(NAME sil_gear_lockstep COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/sil/sil_gear_lockstep.sh
                                       ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(sil_gear_lockstep PROPERTIES LABELS sil TIMEOUT 300)
add_test(NAME sil_recorder_complete COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/sil/sil_recorder_complete.sh
                                            ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(sil_recorder_complete PROPERTIES LABELS sil TIMEOUT 300)
add_test(NAME replay_bit_exact COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/sil/replay_bit_exact.sh
                                       ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(replay_bit_exact PROPERTIES LABELS sil TIMEOUT 300)
add_test(NAME sil_speed_schedule COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/sil/sil_speed_schedule.sh
                                         ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(sil_speed_schedule PROPERTIES LABELS sil TIMEOUT 300)
add_test(NAME tools_write_failures COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/tools/tools_write_failures.sh
                                           ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR})
set_tests_properties(tools_write_failures PROPERTIES LABELS integration TIMEOUT 900)  # ASan on a loaded machine: 300 s was not enough
add_test(NAME python_tools_outputs COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_python_outputs.py ${CMAKE_SOURCE_DIR})
set_tests_properties(python_tools_outputs PROPERTIES LABELS unit)
add_test(NAME sil_realistic_walk COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sil/realistic_walk.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(sil_realistic_walk PROPERTIES LABELS sil TIMEOUT 300)
add_test(NAME sil_harsh_walk COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sil/harsh_walk.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(sil_harsh_walk PROPERTIES LABELS sil TIMEOUT 300)
add_test(NAME sil_harsh_slope_walk COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sil/harsh_slope_walk.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(sil_harsh_slope_walk PROPERTIES LABELS sil TIMEOUT 300)
add_executable(foreign-state sil/foreign_state_main.cpp)
target_link_libraries(foreign-state PRIVATE lcmtypes_cpp message_auth project_warnings)
add_test(NAME sil_input_restarts COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/sil/sil_input_restarts.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(sil_input_restarts PROPERTIES LABELS sil RUN_SERIAL TRUE TIMEOUT 120)
add_dependencies(test_firmware_loop foreign-state firmware-arm)
# A publisher without the operator's key, and a replayer of what it captured (issue 25).
add_executable(foreign-command sil/foreign_command_main.cpp)
target_include_directories(foreign-command PRIVATE ${CMAKE_SOURCE_DIR}/firmware)
target_link_libraries(foreign-command PRIVATE lcmtypes_cpp message_auth project_warnings)
add_test(NAME sil_signed_commands COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/sil/sil_signed_commands.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(sil_signed_commands PROPERTIES LABELS sil RUN_SERIAL TRUE TIMEOUT 180)
add_dependencies(test_firmware_loop foreign-command firmware-keygen)
add_test(NAME sil_summary_repeatable COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/sil/sil_summary_repeatable.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(sil_summary_repeatable PROPERTIES LABELS sil TIMEOUT 300)
add_test(NAME sil_process_faults COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/sil/sil_process_faults.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(sil_process_faults PROPERTIES LABELS sil RUN_SERIAL TRUE TIMEOUT 120)
add_test(NAME sil_disturbance_trips COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/sil/sil_disturbance_trips.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(sil_disturbance_trips PROPERTIES LABELS sil RUN_SERIAL TRUE TIMEOUT 180)
add_test(NAME lcm_spy_under_xvfb COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/sil/lcm_spy_smoke.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(lcm_spy_under_xvfb PROPERTIES LABELS sil RUN_SERIAL TRUE TIMEOUT 120)
# The viewer as a person sees it (docs/viewer.md): a short SIL walk, tools/view at one instant, a
# headless-chromium screenshot; the robot's pixels where its URDF pose projects, none with
# --hide-robot (the negative control). Skipped (77) only when chromium is not installed.
add_test(NAME viewer_screenshot COMMAND ${NETNS_RUN} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_screenshot.py
                                        ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(viewer_screenshot PROPERTIES LABELS viewer RUN_SERIAL TRUE TIMEOUT 400 SKIP_RETURN_CODE 77)
# The viewer's pure-Python LCM decoding against lcm-gen's hashes, and on a log being written.
add_test(NAME python_lcmlog COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/test_lcmlog.py ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(python_lcmlog PROPERTIES LABELS unit)
add_test(NAME regenerate_gait_400g COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gains/regenerate_gait.sh ${CMAKE_BINARY_DIR}/bin
                                          ${CMAKE_SOURCE_DIR}/gains/gait_400g.json)
set_tests_properties(regenerate_gait_400g PROPERTIES LABELS integration TIMEOUT 300)

# Sanitizer builds (cmake/Sanitizers.cmake, presets asan/tsan): ASan/TSan slow the loop 5-20x, so
# the timed loop's rate and deadline thresholds say nothing there. It must still run all its cases
# to the end, with no sanitizer report and no allocation on the loop thread (counted through the
# sanitizer's malloc hook, see support/allocation_counter.cpp).
if(BIPED_SANITIZE)
  # A whole Ceres gait design runs 5-20x slower under ASan and timed out at 300 s on CI's 2
  # cores, so in the sanitizer builds it leaves the asan preset's labels. The design code still
  # runs there in test_gain_library (label integration).
  set_tests_properties(regenerate_gait_400g PROPERTIES LABELS design)
  set_tests_properties(firmware_timed_loop PROPERTIES
    PASS_REGULAR_EXPRESSION "\\[==========\\] [0-9]+ tests? from [0-9]+ test suites? ran"
    FAIL_REGULAR_EXPRESSION "ThreadSanitizer|AddressSanitizer|LeakSanitizer|runtime error|loop-thread allocations [1-9]")
endif()

# The robot as it is: sensor models, robot profiles, finite-difference velocities.
project_gtest(test_sensor_models unit sil/test_sensor_models.cpp LIBS sil_sensors)
project_gtest(test_robot_profile unit sil/test_robot_profile.cpp LIBS sil_sensors)
# --robot-scale (prefix robmap_: the robustness map's tests run together, -R robmap).
project_gtest_plain(test_robot_scale sil/test_robot_scale.cpp LIBS sil_sensors)
gtest_discover_tests(test_robot_scale TEST_PREFIX robmap_ PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
project_gtest(test_payload_schedule unit sil/test_payload_schedule.cpp LIBS sil_sensors)
project_gtest(test_robot_walks sil sil/test_robot_walks.cpp LIBS walk_session gain_library)
project_gtest(test_midstep_pickup sil sil/test_midstep_pickup.cpp LIBS walk_session gain_library)

# The campaign engine (tools/campaign-engine) on tiny dwell campaigns, Dask on 127.0.0.1 only.
foreach(engine_test workers kinds resume kill external)
  add_test(NAME engine_${engine_test}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/engine/test_campaign_engine.py ${CMAKE_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR} ${engine_test})
  # Label campaign: they need the campaign binary, which the sanitizer builds (labels unit and
  # integration) do not build.
  set_tests_properties(engine_${engine_test} PROPERTIES LABELS campaign TIMEOUT 300)
endforeach()
add_test(NAME engine_progress COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/engine/test_progress.py ${CMAKE_SOURCE_DIR})
set_tests_properties(engine_progress PROPERTIES LABELS unit)
# tools/fault-campaign on the engine: 4 lockstep levels x 3 seeds over LCM, 1 and 2 workers.
add_test(NAME engine_faults
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/engine/test_fault_campaign.py ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR})
set_tests_properties(engine_faults PROPERTIES LABELS campaign TIMEOUT 600)

# tools/robustness-map at CI size on the engine (docs/robustness.md), and walk's push at a step.
foreach(robmap_test quick push usage)
  add_test(NAME robmap_${robmap_test}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_robustness_map.py ${CMAKE_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR} ${robmap_test})
  set_tests_properties(robmap_${robmap_test} PROPERTIES LABELS campaign TIMEOUT 300)
endforeach()

# Commissioning: the robot file, and the identification held against the plant's truth.
project_gtest(test_robot_file unit tools/test_robot_file.cpp LIBS robot_file gain_library)
project_gtest(test_commission integration tools/test_commission.cpp LIBS commissioning ode_plant)
target_include_directories(test_commission PRIVATE ${CMAKE_SOURCE_DIR}/sil)
project_gtest(test_commission_harsh sil tools/test_commission_harsh.cpp LIBS commissioning ode_plant)
add_test(NAME sil_robot_file COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/sil/sil_robot_file.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(sil_robot_file PROPERTIES LABELS sil TIMEOUT 600)
add_test(NAME sil_commission_from_log COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/sil/sil_commission_from_log.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(sil_commission_from_log PROPERTIES LABELS sil TIMEOUT 600)

# The tools' shared Python modules, their --help and exit codes, and the style of all project code.
add_test(NAME python_pylib_stats COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_pylib_stats.py ${CMAKE_SOURCE_DIR})
set_tests_properties(python_pylib_stats PROPERTIES LABELS unit)
add_test(NAME python_pylib_batch COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_pylib_batch.py ${CMAKE_SOURCE_DIR})
set_tests_properties(python_pylib_batch PROPERTIES LABELS unit)
add_test(NAME python_pylib_robot_files COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_pylib_robot_files.py ${CMAKE_SOURCE_DIR})
set_tests_properties(python_pylib_robot_files PROPERTIES LABELS unit)
add_test(NAME tools_help COMMAND ${NETNS_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/tools/tools_help.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(tools_help PROPERTIES LABELS unit TIMEOUT 300)
# The baseline is for the plain RelWithDebInfo build: a sanitizer's instrumentation multiplies the counts
# (and valgrind cannot run under ASan), so other builds do not register it.
if(BIPED_SANITIZE STREQUAL "" AND CMAKE_BUILD_TYPE STREQUAL "RelWithDebInfo")
  add_test(NAME instruction_counts COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/instruction_counts.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(instruction_counts PROPERTIES LABELS integration TIMEOUT 600)
endif()
add_test(NAME tools_style_check COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/style_check_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(tools_style_check PROPERTIES LABELS unit TIMEOUT 300)
add_test(NAME style COMMAND ${CMAKE_SOURCE_DIR}/tools/style-check)
set_tests_properties(style PROPERTIES LABELS unit TIMEOUT 300)

# The bare-metal Cortex-M7 link refuses malloc (tools/targets/cortex-m7): only where its toolchain is.
find_program(ARM_NONE_EABI_GXX arm-none-eabi-g++)
if(ARM_NONE_EABI_GXX)
  add_test(NAME m7_link_refuses_malloc COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/targets/m7_link_refuses_malloc.sh
                                               ${CMAKE_BINARY_DIR}/cortex-m7-link)
  set_tests_properties(m7_link_refuses_malloc PROPERTIES LABELS target TIMEOUT 1200)
endif()
