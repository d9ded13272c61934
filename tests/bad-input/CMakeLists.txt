# The bad-input catalogue (cases.toml): one test per malformed file, each
# run through the maniac binary as a user would run it.
maniac_test(bad_input_tests bad_input_test.cpp)
target_link_libraries(bad_input_tests PRIVATE maniac_emulator)
target_compile_definitions(bad_input_tests PRIVATE MANIAC_BINARY="$<TARGET_FILE:maniac>")
add_dependencies(bad_input_tests maniac)
