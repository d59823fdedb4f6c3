find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per suite (a folder of *_test.cpp files), registered test by test.
#   motionpath_add_suite(NAME name DIR dir LIBS libs... LABELS labels...)
function(motionpath_add_suite)
  cmake_parse_arguments(arg "" "NAME;DIR" "LIBS;LABELS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${arg_DIR}/*_test.cpp ${arg_DIR}/*_support.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${arg_NAME} ${sources})
  target_link_libraries(${arg_NAME} PRIVATE ${arg_LIBS} GTest::gtest GTest::gtest_main GTest::gmock
                        motionpath_warnings)
  target_compile_definitions(${arg_NAME} PRIVATE MOTIONPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(TARGET motionpath)
    target_compile_definitions(${arg_NAME} PRIVATE MOTIONPATH_BINARY="$<TARGET_FILE:motionpath>")
    add_dependencies(${arg_NAME} motionpath)
  endif()
  gtest_discover_tests(${arg_NAME} PROPERTIES LABELS "${arg_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

motionpath_add_suite(NAME core_tests DIR ${CMAKE_CURRENT_SOURCE_DIR}/core LIBS motion_core motion_io LABELS core)
motionpath_add_suite(NAME io_tests DIR ${CMAKE_CURRENT_SOURCE_DIR}/io LIBS motion_io LABELS io)
if(MOTIONPATH_BUILD_APP)
  motionpath_add_suite(NAME cli_tests DIR ${CMAKE_CURRENT_SOURCE_DIR}/cli LIBS motion_cli LABELS cli)
  motionpath_add_suite(NAME view_tests DIR ${CMAKE_CURRENT_SOURCE_DIR}/view LIBS motion_view
                       LABELS view)
  motionpath_add_suite(NAME render_tests DIR ${CMAKE_CURRENT_SOURCE_DIR}/render
                       LIBS motion_render motion_offscreen LABELS gl)
  motionpath_add_suite(NAME ui_tests DIR ${CMAKE_CURRENT_SOURCE_DIR}/ui LIBS motion_ui LABELS ui)
  motionpath_add_suite(NAME export_tests DIR ${CMAKE_CURRENT_SOURCE_DIR}/export
                       LIBS motion_export nlohmann_json::nlohmann_json LABELS export)
  # rlottie is the real Lottie player of the export tests; without it they report skipped.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(RLOTTIE IMPORTED_TARGET rlottie)
  if(TARGET export_tests AND RLOTTIE_FOUND)
    target_link_libraries(export_tests PRIVATE PkgConfig::RLOTTIE)
    target_compile_definitions(export_tests PRIVATE MOTIONPATH_HAVE_RLOTTIE=1)
  endif()
  add_subdirectory(e2e)
  add_subdirectory(layering)
endif()

# The fuzzers' seed corpora, replayed through the fuzzers' own checks in every build (no libFuzzer
# needed: the replay supplies main()). A regression a fuzzer once found fails the default run.
foreach(fuzzer scene_fuzzer arc_length_fuzzer)
  add_executable(${fuzzer}_corpus_replay ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus_replay.cpp
                 ${PROJECT_SOURCE_DIR}/tests/fuzz/${fuzzer}.cpp)
  target_link_libraries(${fuzzer}_corpus_replay PRIVATE motion_core motionpath_warnings)
  add_test(NAME fuzz_corpus_${fuzzer}
           COMMAND ${fuzzer}_corpus_replay ${PROJECT_SOURCE_DIR}/tests/corpus/${fuzzer})
  set_tests_properties(fuzz_corpus_${fuzzer} PROPERTIES LABELS core)
endforeach()
