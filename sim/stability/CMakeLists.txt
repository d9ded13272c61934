# `maniac bench stability`: numerical stability under stress: long runs, time step, close encounters, ensembles, faults.
add_library(maniac_stability STATIC
  stress.cpp
  emulated.cpp
  long_run.cpp
  time_step.cpp
  encounters.cpp
  ensemble.cpp
  stale.cpp
  tangling.cpp
  faults.cpp
  report.cpp
)
target_include_directories(maniac_stability PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(maniac_stability PUBLIC maniac_report maniac_programs maniac_sim maniac_emulator)
