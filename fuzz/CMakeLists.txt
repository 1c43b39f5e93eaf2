# libFuzzer targets (clang only): configure a separate build dir, e.g.
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DBIPED_FUZZ=ON && cmake --build build-fuzz --target fuzz_state_input
# tools/fuzz does this and runs the fuzzer on a copy of test/fuzz_corpus.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "BIPED_FUZZ needs clang (libFuzzer); ${CMAKE_CXX_COMPILER_ID} found, no fuzz targets")
  return()
endif()

set(BIPED_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

add_executable(fuzz_state_input fuzz_state_input.cpp)
# firmware_app (and through it lcmtypes_cpp, which adds -fno-strict-aliasing for LCM 1.3.1's
# generated code) and the compiled-in gait library.
target_link_libraries(fuzz_state_input PRIVATE firmware_app gain_library lcmtypes_cpp project_warnings)
target_compile_options(fuzz_state_input PRIVATE ${BIPED_FUZZ_FLAGS} -fno-strict-aliasing)
target_link_options(fuzz_state_input PRIVATE ${BIPED_FUZZ_FLAGS})

# Seed corpus generator: a few valid encoded states plus garbage (test/fuzz_corpus is its output).
add_executable(fuzz_make_corpus make_corpus.cpp)
target_link_libraries(fuzz_make_corpus PRIVATE gain_library lcmtypes_cpp biped_model)
target_include_directories(fuzz_make_corpus PRIVATE ${CMAKE_SOURCE_DIR}/firmware)
target_compile_options(fuzz_make_corpus PRIVATE -fno-strict-aliasing)
