add_executable(bench-model model_benchmark.cpp)
target_link_libraries(bench-model PRIVATE biped_model benchmark::benchmark project_warnings)
