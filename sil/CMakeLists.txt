# Software-in-the-loop plants (the plant interface lives here, plant_interface.h).
add_subdirectory(ode)

# What every plant shares: the plant interface, payload schedules, the robot profiles and the
# sensor models (sensors/).
add_library(sil_common STATIC payload_schedule.cpp robot_profile.cpp sensors/robot_sensors.cpp)
target_include_directories(sil_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/firmware)
target_link_libraries(sil_common PUBLIC biped_model PRIVATE project_warnings)

add_executable(sil-plant sil_plant_main.cpp)
target_link_libraries(sil-plant PRIVATE ode_plant sil_common lcmtypes_cpp gain_library project_warnings)
