maniac_fuzz_target(fuzz_scene SEEDS scene SOURCES fuzz_scene.cpp LIBS maniac_sim)
