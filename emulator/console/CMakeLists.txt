# The machine's console: `maniac run` and the monitor (break, step, examine,
# deposit, watch; readline). The machine itself (maniac_emulator) links
# neither CLI11 nor readline.
add_library(maniac_console STATIC
  cli_machine.cpp
  monitor_cli.cpp
  monitor.cpp
  monitor_commands.cpp
  monitor_parse.cpp
  monitor_points.cpp
  monitor_readline.cpp
  raster.cpp
  run_watch.cpp
)
target_link_libraries(maniac_console PUBLIC maniac_emulator CLI11::CLI11 ${READLINE_LIBRARY})
