# `maniac bench accuracy`: run time against error: work-precision diagrams, and the job list that runs sweeps.
add_library(maniac_accuracy STATIC
  jobs.cpp
  overrides.cpp
  measures.cpp
  runner.cpp
  reference.cpp
  result.cpp
  job.cpp
  sweep.cpp
  scatter.cpp
  report.cpp
)
target_include_directories(maniac_accuracy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(maniac_accuracy PUBLIC maniac_report maniac_programs maniac_sim maniac_emulator PkgConfig::CAIRO)
