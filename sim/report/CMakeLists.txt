# `maniac reproduce`: the report of the 1953 computation (report.md,
# report.html and their figures, drawn with cairo).
add_library(maniac_report STATIC
  canvas.cpp
  plot.cpp
  figure_data.cpp
  gas.cpp
  document.cpp
  runs.cpp
  statements.cpp
  sections_front.cpp
  sections_time.cpp
  sections_gas.cpp
  sections_inference.cpp
  robustness.cpp
  own_scenes.cpp
  necessary.cpp
  pool.cpp
  report.cpp
)
target_include_directories(maniac_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(maniac_report PUBLIC maniac_programs maniac_sim maniac_emulator PkgConfig::CAIRO Threads::Threads)
