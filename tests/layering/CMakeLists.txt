# The one-way arrows of docs/design.md, checked by the compiler: a layer compiled with its own
# include roots (motionpath_include_root) reaches its own headers and those below, and an upward
# include fails with "No such file". Each test compiles include_probe.cpp (syntax only) with the
# include directories a layer's target really has.
set(probe ${CMAKE_CURRENT_SOURCE_DIR}/include_probe.cpp)

# motionpath_layering_test(TARGET tgt HEADER <layer/x.hpp> REACHABLE|UNREACHABLE)
function(motionpath_layering_test)
  cmake_parse_arguments(arg "REACHABLE;UNREACHABLE" "TARGET;HEADER" "" ${ARGN})
  string(REGEX REPLACE "[/.]" "_" header_id "${arg_HEADER}")
  if(arg_REACHABLE)
    set(name layering.${arg_TARGET}_reaches_${header_id})
  else()
    set(name layering.${arg_TARGET}_cannot_reach_${header_id})
  endif()
  add_test(NAME ${name}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only
                   "-I$<JOIN:$<TARGET_PROPERTY:${arg_TARGET},INCLUDE_DIRECTORIES>,;-I>"
                   "-DMOTIONPATH_PROBE_HEADER=<${arg_HEADER}>" ${probe}
           COMMAND_EXPAND_LISTS)
  set_tests_properties(${name} PROPERTIES LABELS layering)
  if(arg_UNREACHABLE)
    # Passes only on the missing-header error, so a probe that fails for another reason fails.
    set_tests_properties(${name} PROPERTIES
                         PASS_REGULAR_EXPRESSION "${arg_HEADER}: No such file or directory")
  endif()
endfunction()

# Upward includes fail.
foreach(header io/file_io.hpp view/view_transform.hpp export/export_motion.hpp
               render/canvas_renderer.hpp ui/editor.hpp cli/cli.hpp)
  motionpath_layering_test(TARGET motion_core HEADER ${header} UNREACHABLE)
endforeach()
foreach(header view/view_transform.hpp render/canvas_renderer.hpp ui/editor.hpp cli/cli.hpp)
  motionpath_layering_test(TARGET motion_io HEADER ${header} UNREACHABLE)
endforeach()
foreach(header render/canvas_renderer.hpp ui/editor.hpp cli/cli.hpp)
  motionpath_layering_test(TARGET motion_export HEADER ${header} UNREACHABLE)
endforeach()
foreach(header render/canvas_renderer.hpp ui/editor.hpp cli/cli.hpp)
  motionpath_layering_test(TARGET motion_view HEADER ${header} UNREACHABLE)
endforeach()
foreach(header ui/editor.hpp cli/cli.hpp)
  motionpath_layering_test(TARGET motion_render HEADER ${header} UNREACHABLE)
endforeach()
motionpath_layering_test(TARGET motion_ui HEADER cli/cli.hpp UNREACHABLE)
motionpath_layering_test(TARGET motion_cli HEADER ui/editor.hpp UNREACHABLE)

# Downward includes work (so the failures above are the roots at work, not a broken probe).
motionpath_layering_test(TARGET motion_core HEADER core/motion.hpp REACHABLE)
motionpath_layering_test(TARGET motion_view HEADER core/scene.hpp REACHABLE)
motionpath_layering_test(TARGET motion_render HEADER view/view_transform.hpp REACHABLE)
motionpath_layering_test(TARGET motion_ui HEADER view/scene_bounds.hpp REACHABLE)
motionpath_layering_test(TARGET motion_cli HEADER render/canvas_renderer.hpp REACHABLE)
motionpath_layering_test(TARGET motion_io HEADER core/scene_json.hpp REACHABLE)
motionpath_layering_test(TARGET motion_export HEADER io/file_io.hpp REACHABLE)
