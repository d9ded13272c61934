# Tests of sim/speed/: the fast and the instrumented loop agree on the historical programs.
maniac_test(speed_tests loops_agree_test.cpp)
target_link_libraries(speed_tests PRIVATE maniac_speed)
