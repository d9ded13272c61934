# The historical programs driven on the emulator and compared with the native
# models: tapes from scenes, printouts read back, machine time per cycle.
add_library(maniac_programs STATIC
  comparison.cpp
  program.cpp
  picture_frame.cpp
  registry.cpp
)
target_include_directories(maniac_programs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(maniac_programs PUBLIC maniac_sim maniac_asm maniac_emulator)
maniac_cold(comparison.cpp registry.cpp)
target_sources(maniac_programs PRIVATE neighbour_program.cpp)
target_sources(maniac_programs PRIVATE trace.cpp)
target_sources(maniac_programs PRIVATE tight40.cpp neighbour_tight_program.cpp)
target_sources(maniac_programs PRIVATE jacobian40.cpp jacobian_program.cpp)
target_sources(maniac_programs PRIVATE metropolis40.cpp metropolis_program.cpp)
# The Jacobian program's time table (docs/programs.md).
add_executable(jacobian_report jacobian_report.cpp)
target_link_libraries(jacobian_report PRIVATE maniac_programs)
# The tight neighbour program's time table (docs/programs.md).
add_executable(tight_report tight_report.cpp)
target_link_libraries(tight_report PRIVATE maniac_programs)
# The Metropolis program's time table (docs/programs.md).
add_executable(metropolis_report metropolis_report.cpp)
target_link_libraries(metropolis_report PRIVATE maniac_programs)
