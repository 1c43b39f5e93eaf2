# The robot model: header-only, fixed-size Eigen, templated on the scalar.
add_library(biped_model INTERFACE)
target_include_directories(biped_model INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(biped_model INTERFACE Eigen3::Eigen)

# The control law and stance bookkeeping (double, no heap in the loop).
add_library(biped_control STATIC control/hzd_control_law.cpp control/stance_tracker.cpp control/walking_controller.cpp)
target_link_libraries(biped_control PUBLIC biped_model PRIVATE project_warnings)
