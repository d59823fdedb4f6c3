# motion_cli: the headless commands (sample, info, render). Core + render on OSMesa; no display.
find_package(Threads REQUIRED)
file(GLOB motion_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(motion_cli STATIC ${motion_cli_sources})
add_library(motionpath::cli ALIAS motion_cli)
target_include_directories(motion_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(motion_cli SYSTEM PRIVATE /usr/include/stb)
target_link_libraries(motion_cli PUBLIC motion_core motion_io motion_render motion_offscreen
                      PRIVATE Threads::Threads nlohmann_json::nlohmann_json motionpath_warnings)
