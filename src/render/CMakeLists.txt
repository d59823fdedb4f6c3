# motion_render: the canvas renderer. Draws into whatever GL 3.3 core context is current (a GLFW
# window's or an OSMesa one); GL entry points come from a glad loader generated at build time and
# loaded through a get-proc-address function. Knows core; knows nothing of ImGui or GLFW.

# --- GL loader (Debian's python3-glad; --reproducible: use the bundled spec, no network) ------
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(glad_dir ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${glad_dir}/src/gl.c ${glad_dir}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --api gl:core=3.3 --out-path ${glad_dir} --reproducible --quiet c
  COMMENT "Generating the GL 3.3 core loader with glad"
  VERBATIM)
add_library(motion_glad STATIC ${glad_dir}/src/gl.c)
target_include_directories(motion_glad SYSTEM PUBLIC ${glad_dir}/include)
set_target_properties(motion_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# --- Shaders, embedded ------------------------------------------------------------------------
file(GLOB shader_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
     ${PROJECT_SOURCE_DIR}/shaders/*.frag)
set(shaders_header ${CMAKE_CURRENT_BINARY_DIR}/generated/render/shaders_embedded.hpp)
add_custom_command(
  OUTPUT ${shaders_header}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${shaders_header} -DNAMESPACE=mp::shaders
          "-DINPUTS=${shader_files}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${shader_files} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding shaders"
  VERBATIM)

# --- The renderer -------------------------------------------------------------------------------
file(GLOB motion_render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER motion_render_sources EXCLUDE REGEX "offscreen_osmesa\\.cpp$")
add_library(motion_render STATIC ${motion_render_sources} ${shaders_header})
add_library(motionpath::render ALIAS motion_render)
motionpath_include_root(motion_render render)
target_include_directories(motion_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(motion_render PUBLIC motion_view motion_core motion_glad
                      PRIVATE motionpath_warnings)

# --- Offscreen contexts (OSMesa, core profile) for the CLI and the GL tests ---------------------
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(motion_offscreen STATIC ${CMAKE_CURRENT_SOURCE_DIR}/offscreen_osmesa.cpp)
add_library(motionpath::offscreen ALIAS motion_offscreen)
target_link_libraries(motion_offscreen PUBLIC motion_render PRIVATE PkgConfig::OSMESA motionpath_warnings)
