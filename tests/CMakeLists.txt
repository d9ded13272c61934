find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per room, named like the room it tests.
function(maniac_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE MANIAC_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}")
  if(MANIAC_SANITIZE OR MANIAC_FUZZ)  # the fuzz build is sanitized too, and runs the suite in CI
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/lsan_suppressions.cpp)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "MANIAC_HOME=${PROJECT_SOURCE_DIR}")
endfunction()

# A fuzz target: maniac_fuzz_target(NAME SEEDS FOLDER SOURCES ... LIBS ...).
# In the fuzz build (MANIAC_FUZZ, clang only) a libFuzzer program and a 30 s
# ctest run of it (label fuzz) over its seeds in tests/fuzz/FOLDER/; what the
# run finds goes to a scratch folder in the build tree (libFuzzer writes to its
# first folder only). In every other build a plain test, NAME_replay, that
# puts each file of tests/fuzz/FOLDER/ through the same checks. The target
# fuzz_targets builds them all (.ci/run).
if(MANIAC_FUZZ)
  add_custom_target(fuzz_targets)
endif()
function(maniac_fuzz_target name)
  cmake_parse_arguments(PARSE_ARGV 1 fuzz "" "SEEDS" "SOURCES;LIBS")
  set(seeds ${PROJECT_SOURCE_DIR}/tests/fuzz/${fuzz_SEEDS})
  if(MANIAC_FUZZ)
    add_executable(${name} ${fuzz_SOURCES})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE ${fuzz_LIBS})
    add_dependencies(fuzz_targets ${name})
    set(scratch ${CMAKE_CURRENT_BINARY_DIR}/${name}-corpus)
    file(MAKE_DIRECTORY ${scratch})
    add_test(NAME ${name} COMMAND ${name} -seed=1 -max_total_time=30 -timeout=10 -rss_limit_mb=2048 ${scratch} ${seeds})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "MANIAC_HOME=${PROJECT_SOURCE_DIR}" LABELS fuzz)
  else()
    maniac_test(${name}_replay ${fuzz_SOURCES} ${PROJECT_SOURCE_DIR}/tests/fuzz_replay_test.cpp)
    target_link_libraries(${name}_replay PRIVATE ${fuzz_LIBS})
    target_compile_definitions(${name}_replay PRIVATE MANIAC_FUZZ_TARGET=${name} MANIAC_FUZZ_INPUTS="${seeds}")
  endif()
endfunction()

add_subdirectory(emulator)
add_subdirectory(asm)
add_subdirectory(sim)
add_subdirectory(programs)
add_subdirectory(report)
add_subdirectory(accuracy)
add_subdirectory(stability)
add_subdirectory(speed)
add_subdirectory(bad-input)
add_subdirectory(faults)
add_subdirectory(docs)

add_subdirectory(emulator/fuzz)
add_subdirectory(sim/fuzz)
