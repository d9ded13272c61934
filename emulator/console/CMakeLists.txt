# The machine's console: `maniac run` and the monitor (break, step, examine,
# deposit, watch; readline). The machine itself (maniac_emulator) links
# neither CLI11 nor readline.
add_library(maniac_console STATIC
  cli_machine.cpp
  monitor_attach.cpp
  monitor_cli.cpp
  monitor.cpp
  monitor_commands.cpp
  monitor_parse.cpp
  monitor_points.cpp
  monitor_readline.cpp
  raster.cpp
  raster_png.cpp
  run_watch.cpp
)
# cairo only for `show raster ... png FILE` (raster_png.cpp): the same library the
# report's pictures use, not the report's canvas (emulator/ links nothing of sim/).
target_link_libraries(maniac_console PUBLIC maniac_emulator CLI11::CLI11 ${READLINE_LIBRARY} PkgConfig::CAIRO)
