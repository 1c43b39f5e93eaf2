# The robot model: header-only, fixed-size Eigen, templated on the scalar.
add_library(biped_model INTERFACE)
target_include_directories(biped_model INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(biped_model INTERFACE Eigen3::Eigen)
