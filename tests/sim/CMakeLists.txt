maniac_test(sim_tests
  scene_test.cpp
  neighbour_test.cpp
  tie_rule_test.cpp
  walls_test.cpp
  momentum_test.cpp
  cell_list_test.cpp
  setup_test.cpp
  jacobian_test.cpp
  fixed40_test.cpp
  cli_test.cpp
)
target_link_libraries(sim_tests PRIVATE maniac_sim)

# Native checkpoints: saved and resumed in process for every kind of run, and
# `maniac native` killed with SIGKILL and resumed.
maniac_test(native_checkpoint_tests checkpoint_test.cpp)
target_link_libraries(native_checkpoint_tests PRIVATE maniac_sim)
target_compile_definitions(native_checkpoint_tests PRIVATE MANIAC_BINARY="$<TARGET_FILE:maniac>")
add_dependencies(native_checkpoint_tests maniac)
