# motionpath: the editor window and frame loop, and the command-line dispatch.
find_package(glfw3 3.3 REQUIRED)
file(GLOB motionpath_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(motionpath ${motionpath_sources})
target_link_libraries(motionpath PRIVATE motion_cli motion_ui glfw ${CMAKE_DL_LIBS} motionpath_warnings)
# Tests and scripts find the binary at a fixed place.
set_target_properties(motionpath PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
