# The generated gait library (tools/make-gain-library), compiled into the firmware as constants.
add_library(gain_library INTERFACE)
target_include_directories(gain_library INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gain_library INTERFACE biped_model)
