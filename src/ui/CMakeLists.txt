# motion_ui: ImGui panels, canvas tools, plots, status bar, the editor document and undo.
# Knows core and render; the window and the ImGui platform backend live in src/app.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
file(GLOB motion_ui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(motion_ui STATIC ${motion_ui_sources})
add_library(motionpath::ui ALIAS motion_ui)
motionpath_include_root(motion_ui ui)
target_link_libraries(motion_ui PUBLIC motion_core motion_io motion_view motion_export motion_render PkgConfig::IMGUI
                      PRIVATE motionpath_warnings)
