# The ODE software-in-the-loop plant. Headers are included as "ode/<file>.h" (this directory's
# parent is on the include path), so no file here may share a name with an ODE header
# (/usr/include/ode/*.h: ode.h, contact.h, common.h, objects.h, ...).
add_library(ode_plant STATIC
  ode_runtime.cpp
  ode_robot.cpp
  robot_measurement.cpp
  ground_contact.cpp
  disturbances.cpp
  coulomb_bound.cpp
  ode_plant.cpp
  sensor_truth_source.cpp)
target_include_directories(ode_plant PUBLIC ${CMAKE_SOURCE_DIR}/sil ${CMAKE_SOURCE_DIR}/firmware)
# ODE's headers are third-party C: never let their warnings fail the build.
if(ODE_INCLUDE_DIRS)
  target_include_directories(ode_plant SYSTEM PUBLIC ${ODE_INCLUDE_DIRS})
endif()
target_link_libraries(ode_plant PUBLIC sil_interface biped_model biped_control PkgConfig::ODE PRIVATE project_warnings)
