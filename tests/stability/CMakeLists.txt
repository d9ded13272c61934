# Tests of sim/stability/: each stress case asserts the property it checks.
maniac_test(stability_tests
  long_run_test.cpp
  time_step_test.cpp
  encounters_test.cpp
  ensemble_test.cpp
  stale_test.cpp
  tangling_test.cpp
  faults_test.cpp
  scene_shift_test.cpp
  robustness_test.cpp
)
target_link_libraries(stability_tests PRIVATE maniac_stability)

# The reduced report as CI runs it (under 2 minutes on the 2-core machine).
add_test(NAME stability.quick_report
         COMMAND maniac bench stability --quick --out ${CMAKE_CURRENT_BINARY_DIR}/quick-report)
set_tests_properties(stability.quick_report PROPERTIES ENVIRONMENT "MANIAC_HOME=${PROJECT_SOURCE_DIR}" LABELS stability TIMEOUT 300)

# A command's own default folder (out/robustness) is made with its parent, in
# a fresh folder; a folder one names is made only inside an existing one
# (tests/bad-input/cases.toml, *_parent_missing).
add_test(NAME stability.robustness_default_folder
         COMMAND ${CMAKE_COMMAND} -DEXPECT=0 "-DREGEX=wrote out/robustness/robustness.md" -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/robustness-default
                 -P ${PROJECT_SOURCE_DIR}/tests/emulator/cli/expect.cmake -- $<TARGET_FILE:maniac> bench robustness --quick)
set_tests_properties(stability.robustness_default_folder PROPERTIES ENVIRONMENT "MANIAC_HOME=${PROJECT_SOURCE_DIR}" LABELS stability)
