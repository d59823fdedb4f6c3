# motion_export: the motion written into other tools' formats (Lottie, CSS, SVG, After Effects
# keys, CSV), our own evaluators of those formats (to state each export's error), and SVG path
# import. Knows core and the GL-free view maths (motion_view: ViewTransform, scene_bounds, the
# canvas style), never GL; nlohmann-json privately.
file(GLOB motion_export_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(motion_export STATIC ${motion_export_sources})
add_library(motionpath::export ALIAS motion_export)
motionpath_include_root(motion_export export)
target_link_libraries(motion_export PUBLIC motion_core motion_io motion_view
                      PRIVATE nlohmann_json::nlohmann_json motionpath_warnings)
