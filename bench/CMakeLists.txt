add_executable(bench-model model_benchmark.cpp)
target_link_libraries(bench-model PRIVATE biped_model benchmark::benchmark project_warnings)

add_executable(bench-control control_benchmark.cpp auth_benchmark.cpp)
target_link_libraries(bench-control PRIVATE biped_control gain_library message_auth lcmtypes_cpp benchmark::benchmark
                                            benchmark::benchmark_main project_warnings)

# The workloads whose instruction counts CI tracks (tools/instruction-counts, under callgrind).
add_executable(tick-workload tick_workload.cpp)
target_link_libraries(tick-workload PRIVATE biped_control gain_library project_warnings)

# The bus's own cost beside each firmware run (tools/timing-report): a bare command over LCM.
add_executable(lcm-bare-latency lcm_bare_latency.cpp)
target_link_libraries(lcm-bare-latency PRIVATE firmware_app project_warnings)
