# motion_cli: the headless commands (sample, info, render). Core + render on OSMesa; no display.
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
file(GLOB motion_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(motion_cli STATIC ${motion_cli_sources})
add_library(motionpath::cli ALIAS motion_cli)
motionpath_include_root(motion_cli cli)
target_link_libraries(motion_cli PUBLIC motion_core motion_io motion_render motion_offscreen motion_export
                      PRIVATE Threads::Threads ZLIB::ZLIB nlohmann_json::nlohmann_json motionpath_warnings)
