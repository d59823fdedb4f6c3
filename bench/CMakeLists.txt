# Google Benchmark programs: they report, they do not assert (not registered with ctest).
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE motion_core benchmark::benchmark benchmark::benchmark_main
                        motionpath_warnings)
  # The repository, for benchmarks that read assets (__FILE__ may be relative under ccache).
  target_compile_definitions(${name} PRIVATE MOTIONPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(MOTIONPATH_BUILD_APP)
    target_link_libraries(${name} PRIVATE motion_cli)
    target_compile_definitions(${name} PRIVATE MOTIONPATH_BINARY="$<TARGET_FILE:motionpath>")
    add_dependencies(${name} motionpath)
  endif()
endforeach()
