# `maniac bench speed`: the emulator against the native 40-bit model of the same computation, timed in one run.
add_library(maniac_speed STATIC
  cli.cpp
)
target_include_directories(maniac_speed PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(maniac_speed PUBLIC maniac_programs maniac_sim maniac_emulator CLI11::CLI11)
