# libFuzzer targets (clang only; the `fuzz` preset). Each fuzzer links the motion core, and the core
# itself is rebuilt with the same coverage and sanitizer instrumentation so that the fuzzer sees
# its branches and ASan/UBSan see its memory and arithmetic. scripts/fuzz runs them.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MOTIONPATH_FUZZ needs clang (libFuzzer); configure with the `fuzz` preset")
endif()

# -fno-sanitize-recover=all turns every UBSan report into a crash the fuzzer records.
set(motionpath_fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
target_compile_options(motion_core PRIVATE -fsanitize=fuzzer-no-link ${motionpath_fuzz_sanitizers})

function(motionpath_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${motionpath_fuzz_sanitizers})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE motion_core motionpath_warnings)
endfunction()

motionpath_add_fuzzer(scene_fuzzer)       # parse_scene, then the Motion it accepts
motionpath_add_fuzzer(arc_length_fuzzer)  # ArcLengthTable lookups on random curves
