# Google Benchmark programs: they report, they do not assert. Each is registered with ctest under
# the label "bench" (a short run, so the suite shows the figures and catches a benchmark that
# crashes); `ctest -L bench` runs only them, `-LE bench` leaves them out. Figures for the docs come
# from longer runs by hand (the commands are in each file's header and in docs/).
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE motion_core motion_io benchmark::benchmark benchmark::benchmark_main
                        motionpath_warnings)
  # The repository, for benchmarks that read assets (__FILE__ may be relative under ccache).
  target_compile_definitions(${name} PRIVATE MOTIONPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(MOTIONPATH_BUILD_APP)
    target_link_libraries(${name} PRIVATE motion_cli)
    target_compile_definitions(${name} PRIVATE MOTIONPATH_BINARY="$<TARGET_FILE:motionpath>")
    add_dependencies(${name} motionpath)
  endif()
  if(MOTIONPATH_BUILD_TESTS)
    add_test(NAME bench.${name} COMMAND ${name} --benchmark_min_time=0.05)
    # Alone on the machine: a benchmark beside other tests measures the others.
    set_tests_properties(bench.${name} PROPERTIES LABELS bench RUN_SERIAL TRUE TIMEOUT 600)
  endif()
  # The editor model (no window, no ImGui calls) lives in motion_ui.
  if(name STREQUAL "model_bench")
    if(NOT MOTIONPATH_BUILD_APP)
      set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL TRUE)
    else()
      target_link_libraries(${name} PRIVATE motion_ui)
    endif()
  endif()
endforeach()

# Issue 13's lookup table side by side with three.js itself (Node.js; scripts/dev installs three
# with npm into bench/three_js). A short run that checks both programs still measure every case;
# the figures for the docs come from `bench/lookup_comparison.py` with its default rounds.
find_program(MOTIONPATH_NODE node)
find_package(Python3 COMPONENTS Interpreter)
if(MOTIONPATH_BUILD_TESTS AND MOTIONPATH_NODE AND Python3_Interpreter_FOUND
   AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/three_js/node_modules/three/package.json)
  add_test(NAME bench.lookup_comparison
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/lookup_comparison.py --rounds 1
                   --min-time 0.05 --bench $<TARGET_FILE:arc_length_bench>)
  set_tests_properties(bench.lookup_comparison PROPERTIES LABELS bench RUN_SERIAL TRUE TIMEOUT 600)
endif()
