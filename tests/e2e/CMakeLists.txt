# End-to-end tests: the real editor under Xvfb, driven with xdotool (scripts/dev test starts Xvfb
# and exports DISPLAY). Without a display they report "skipped" (exit 77), not failed. They share
# the display and its keyboard focus, so they run one at a time.
find_program(BASH_EXECUTABLE bash REQUIRED)
file(GLOB e2e_scripts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_e2e.sh)
foreach(script ${e2e_scripts})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME e2e_${name} COMMAND ${BASH_EXECUTABLE} ${script} $<TARGET_FILE:motionpath>)
  set_tests_properties(e2e_${name} PROPERTIES LABELS e2e TIMEOUT 300 SKIP_RETURN_CODE 77
                                              RUN_SERIAL TRUE)
endforeach()
