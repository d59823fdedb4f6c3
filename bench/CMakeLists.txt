# Google Benchmark programs: they report, they do not assert (not registered with ctest).
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE motion_core motion_io benchmark::benchmark benchmark::benchmark_main
                        motionpath_warnings)
  if(MOTIONPATH_BUILD_APP)
    target_link_libraries(${name} PRIVATE motion_cli)
  endif()
endforeach()
