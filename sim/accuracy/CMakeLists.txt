# `maniac bench accuracy`: run time against error: work-precision diagrams, and the job list that runs sweeps.
add_library(maniac_accuracy STATIC
  cli.cpp
)
target_include_directories(maniac_accuracy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(maniac_accuracy PUBLIC maniac_programs maniac_sim maniac_emulator CLI11::CLI11)
