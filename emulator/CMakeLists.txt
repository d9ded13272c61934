add_library(maniac_emulator STATIC
  atomic_file.cpp
  outputs.cpp
  input_error.cpp
  text_lines.cpp
  word.cpp
  orders.cpp
  image.cpp
  printout.cpp
  profile.cpp
  sensitivity.cpp
  toml.cpp
  toml_file.cpp
  home.cpp
  devices.cpp
  drum.cpp
  read_around.cpp
  machine.cpp
  order_loop.cpp
  state.cpp
  sealed_file.cpp
  trace.cpp
  run_report.cpp
  monitor_history.cpp
)
target_include_directories(maniac_emulator PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(maniac_emulator PUBLIC TOML_HEADER_ONLY=0 TOML_EXCEPTIONS=1
  MANIAC_DEFAULT_HOME="${MANIAC_SOURCE_DIR}")
target_link_libraries(maniac_emulator PUBLIC fmt::fmt tomlplusplus::tomlplusplus)

add_subdirectory(console)
