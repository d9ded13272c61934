maniac_test(sim_tests
  scene_test.cpp
  neighbour_test.cpp
  tie_rule_test.cpp
  surface_test.cpp
  walls_test.cpp
  momentum_test.cpp
  cell_list_test.cpp
  setup_test.cpp
  jacobian_test.cpp
  fixed40_test.cpp
  cli_test.cpp
  scene_keys_test.cpp
)
target_link_libraries(sim_tests PRIVATE maniac_commands)  # cli_test and fixed40_test: the commands

# Native checkpoints: saved and resumed in process for every kind of run, and
# `maniac native` killed with SIGKILL and resumed.
maniac_test(native_checkpoint_tests checkpoint_test.cpp)
target_link_libraries(native_checkpoint_tests PRIVATE maniac_sim)
target_compile_definitions(native_checkpoint_tests PRIVATE MANIAC_BINARY="$<TARGET_FILE:maniac>")
add_dependencies(native_checkpoint_tests maniac)

# Snapshots (sim/snapshots.*): `maniac native`, `compare` and `reproduce`
# write the points as CSV, VTK PolyData and a ParaView collection, read back
# here and checked against the runs' own states.
maniac_test(snapshot_tests snapshots_test.cpp)
target_link_libraries(snapshot_tests PRIVATE maniac_commands)

# README.md's walk-through from a fresh clone to ParaView files and a report, run as written.
add_test(NAME readme_walkthrough COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_walkthrough.sh $<TARGET_FILE:maniac> ${PROJECT_SOURCE_DIR})
set_tests_properties(readme_walkthrough PROPERTIES ENVIRONMENT "MANIAC_HOME=${PROJECT_SOURCE_DIR}" TIMEOUT 600)
