# Tests of sim/accuracy/.
maniac_test(accuracy_test job_test.cpp jobs_test.cpp sweep_test.cpp measures_test.cpp)
target_link_libraries(accuracy_test PRIVATE maniac_accuracy)
target_compile_definitions(accuracy_test PRIVATE MANIAC_BINARY="$<TARGET_FILE:maniac>")
add_dependencies(accuracy_test maniac)
