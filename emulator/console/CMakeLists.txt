# The machine's console: the monitor (break, step, examine, deposit, watch;
# readline) and what `maniac run` shows while it runs. Their command lines
# are in maniac_commands (the top CMakeLists.txt); the machine itself
# (maniac_emulator) links neither CLI11 nor readline.
add_library(maniac_console STATIC
  monitor.cpp
  monitor_attach.cpp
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
target_link_libraries(maniac_console PUBLIC maniac_emulator ${READLINE_LIBRARY} PkgConfig::CAIRO)
maniac_cold(monitor_commands.cpp monitor_parse.cpp monitor_attach.cpp raster.cpp raster_png.cpp)
