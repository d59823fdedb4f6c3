cmake_minimum_required(VERSION 3.25)
project(motionpath VERSION 0.1.0 LANGUAGES C CXX)

# One prefix for every option: MOTIONPATH_*.
option(MOTIONPATH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(MOTIONPATH_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MOTIONPATH_BUILD_APP "Build renderer, CLI and the GLFW/ImGui editor (off: the core alone, for fuzzing)" ON)
option(MOTIONPATH_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(MOTIONPATH_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Warnings on our targets only (system headers of ImGui/GLM are not ours to fix).
add_library(motionpath_warnings INTERFACE)
target_compile_options(motionpath_warnings INTERFACE -Wall -Wextra -Wpedantic)

if(MOTIONPATH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Include roots: each layer's headers are reached as <layer/header.hpp> through a directory of its
# own in the build tree that holds one link, <root>/<layer> -> src/<layer>. A target sees only the
# roots of the layers it links, so an upward include (core including "ui/editor.hpp") fails to
# compile instead of holding by discipline. tests/layering proves it.
function(motionpath_include_root target layer)
  set(root ${PROJECT_BINARY_DIR}/include_roots/${layer})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${layer} ${root}/${layer} SYMBOLIC)
  target_include_directories(${target} PUBLIC ${root})
endfunction()

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_subdirectory(src/core)
add_subdirectory(src/io)
if(MOTIONPATH_BUILD_APP)
  add_subdirectory(src/view)
  add_subdirectory(src/render)
  add_subdirectory(src/export)
  add_subdirectory(src/cli)
  add_subdirectory(src/ui)
  add_subdirectory(src/app)
endif()

if(MOTIONPATH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MOTIONPATH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MOTIONPATH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
