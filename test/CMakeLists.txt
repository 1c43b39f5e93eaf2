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

project_gtest(test_model_dynamics unit model/test_dynamics_consistency.cpp)
project_gtest(test_model_energy unit model/test_energy.cpp)
project_gtest(test_model_impact unit model/test_impact.cpp)
project_gtest(test_model_payload_bank unit model/test_payload_bank.cpp)
project_gtest(test_model_allocations unit model/test_model_allocations.cpp LIBS allocation_counter)

project_gtest(test_model_eval integration tools/test_model_eval.cpp)
target_compile_definitions(test_model_eval PRIVATE MODEL_EVAL_BIN="$<TARGET_FILE:model-eval>")
add_dependencies(test_model_eval model-eval)

find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME urdf_matches_pinocchio
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_urdf_pinocchio.py ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(urdf_matches_pinocchio PROPERTIES LABELS integration)
