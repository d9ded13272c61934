maniac_test(asm_tests
  language_test.cpp
  golden_test.cpp
  bad_input_test.cpp
  round_trip_test.cpp
  large_program_test.cpp
  fuzz_regression_test.cpp
  annotate_test.cpp
)
target_link_libraries(asm_tests PRIVATE maniac_asm)

# The fuzzer, or its replay (tests/CMakeLists.txt).
maniac_fuzz_target(fuzz_assembler SEEDS asm SOURCES fuzz_assembler.cpp LIBS maniac_asm)
