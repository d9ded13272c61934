# The native reference of the 1953 methods: scenes, the stepping plan, the
# neighbour and Jacobian methods, the cell list, diagnostics, the 40-bit model.
add_library(maniac_sim STATIC
  scene.cpp
  scene_keys.cpp
  snapshots.cpp
  scene_word.cpp
  lattice.cpp
  memory.cpp
  geometry.cpp
  neighbours.cpp
  cell_list.cpp
  forces.cpp
  jacobian.cpp
  fixed40.cpp
  fixed40_candidates.cpp
  plan.cpp
  surface.cpp
  diagnostics.cpp
  simulation.cpp
  checkpoint.cpp
  checkpoint_fields.cpp
)
target_include_directories(maniac_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(maniac_sim PUBLIC maniac_emulator Threads::Threads)
maniac_cold(scene.cpp scene_keys.cpp snapshots.cpp checkpoint.cpp checkpoint_fields.cpp)

# Each feature's cost per cycle, on and off (Google Benchmark).
if(MANIAC_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(sim_bench bench/feature_bench.cpp)
    target_link_libraries(sim_bench PRIVATE maniac_sim benchmark::benchmark)
  endif()
endif()
