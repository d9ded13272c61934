add_library(maniac_emulator STATIC
  word.cpp
  orders.cpp
  image.cpp
  printout.cpp
  profile.cpp
  sensitivity.cpp
  devices.cpp
  drum.cpp
  read_around.cpp
  machine.cpp
  order_loop.cpp
  state.cpp
  trace.cpp
  run_report.cpp
  monitor_history.cpp
)
target_include_directories(maniac_emulator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(maniac_emulator PUBLIC maniac_files)
maniac_cold(image.cpp printout.cpp profile.cpp sensitivity.cpp state.cpp run_report.cpp)

add_subdirectory(files)
add_subdirectory(console)
