# motion_view: the GL-free view maths shared by the renderer, the editor and the exports: the
# scene <-> pixel mapping, the grid's steps, the scene's bounds and control-point roles. Knows core.
file(GLOB motion_view_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(motion_view STATIC ${motion_view_sources})
add_library(motionpath::view ALIAS motion_view)
motionpath_include_root(motion_view view)
target_link_libraries(motion_view PUBLIC motion_core PRIVATE motionpath_warnings)
