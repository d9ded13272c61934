# The files every command reads and writes, whatever the machine: located
# input errors, the one reader with its limits, text and TOML files, sealed
# files, atomic writes and the output rule, where the project's data is.
add_library(maniac_files STATIC
  atomic_file.cpp
  outputs.cpp
  input_error.cpp
  text_lines.cpp
  sealed_file.cpp
  toml.cpp
  toml_file.cpp
  home.cpp
)
target_include_directories(maniac_files PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(maniac_files PUBLIC TOML_HEADER_ONLY=0 TOML_EXCEPTIONS=1
  PRIVATE MANIAC_DEFAULT_HOME="${MANIAC_SOURCE_DIR}")
target_link_libraries(maniac_files PUBLIC fmt::fmt tomlplusplus::tomlplusplus)
