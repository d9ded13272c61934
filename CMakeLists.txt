cmake_minimum_required(VERSION 3.25)
project(maniac VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MANIAC_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(MANIAC_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(MANIAC_BENCHMARKS "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)  # GCC 12 false positives inside std::string
endif()
if(MANIAC_FUZZ)
  # Coverage for libFuzzer in every library; fuzz targets link -fsanitize=fuzzer.
  # An undefined-behaviour report stops the fuzzer as a crash does.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MANIAC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_library(READLINE_LIBRARY readline REQUIRED)
find_package(Threads REQUIRED)

# Where the data files live (profiles, scenes, programs); the binaries find them
# here unless MANIAC_HOME names another copy of the tree.
set(MANIAC_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# Code off every run's hot path (file formats, the monitor's commands, the
# assembler, the reports and the accuracy and stability benches, the command
# lines) builds at -O1 in Release: optimising its formatting code at -O3 was
# a third of a fresh build's compiler time and none of a run's time. The
# order loop, read-around, the native models, the programs' drivers, the
# monitor's per-order hooks and the speed bench keep -O3 (docs/performance.md,
# "The main job as users run it": the report byte-identical, reproduce as
# fast). Whole rooms: the list below; single sources: maniac_cold(...) in
# their room's CMakeLists.txt.
function(maniac_cold)
  set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS $<$<CONFIG:Release>:-O1>)
endfunction()

add_subdirectory(emulator)
add_subdirectory(asm)
add_subdirectory(sim)
add_subdirectory(sim/programs)
add_subdirectory(sim/report)
add_subdirectory(sim/accuracy)
add_subdirectory(sim/stability)
add_subdirectory(sim/speed)

# `maniac --version`: the version and the commit, taken again at every build.
set(MANIAC_VERSION_CPP "${CMAKE_CURRENT_BINARY_DIR}/maniac_version.cpp")
add_custom_target(maniac_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${MANIAC_VERSION_CPP} -DVERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/sim/app/version.cmake
  BYPRODUCTS ${MANIAC_VERSION_CPP})
# Every room's subcommands of `maniac` (emulator/cli.hpp): the only sources
# that include CLI11, which costs some 8 s of compiler time each, so they are
# compiled as unity sources, the 15 of them in two (sim/programs/cli.cpp and
# sim/speed/cli.cpp apart: their `using namespace maniac::sim` would reach the
# others). The rooms' libraries below them link no CLI11.
set(MANIAC_COMMAND_SOURCES
  emulator/console/cli_machine.cpp emulator/console/monitor_cli.cpp
  asm/cli.cpp asm/annotate_cli.cpp
  sim/scene_cli.cpp sim/compare.cpp sim/cli.cpp
  sim/report/cli.cpp sim/accuracy/skip.cpp sim/accuracy/cli.cpp sim/stability/cli.cpp
  sim/programs/printout_cli.cpp sim/app/app.cpp)
set(MANIAC_COMMAND_SOURCES_SIM sim/programs/cli.cpp sim/speed/cli.cpp)
add_library(maniac_commands STATIC ${MANIAC_COMMAND_SOURCES} ${MANIAC_COMMAND_SOURCES_SIM} ${MANIAC_VERSION_CPP})
add_dependencies(maniac_commands maniac_version)
set_target_properties(maniac_commands PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(${MANIAC_COMMAND_SOURCES} PROPERTIES UNITY_GROUP commands)
set_source_files_properties(${MANIAC_COMMAND_SOURCES_SIM} PROPERTIES UNITY_GROUP commands_sim)
target_link_libraries(maniac_commands PUBLIC maniac_accuracy maniac_stability maniac_speed maniac_report maniac_programs
                      maniac_sim maniac_asm maniac_console maniac_emulator CLI11::CLI11)

foreach(cold maniac_files maniac_asm maniac_report maniac_accuracy maniac_stability maniac_commands)
  target_compile_options(${cold} PRIVATE $<$<CONFIG:Release>:-O1>)
endforeach()

add_executable(maniac sim/app/main.cpp)
target_link_libraries(maniac PRIVATE maniac_commands)
# A sanitized maniac (tests run it: the bad-input catalogue, the stability
# report) is told of the system libraries' deliberate leaks as the test
# programs are (fontconfig's cache, under cairo's text).
if(MANIAC_SANITIZE OR MANIAC_FUZZ)
  target_sources(maniac PRIVATE tests/lsan_suppressions.cpp)
endif()

enable_testing()
add_subdirectory(tests)
