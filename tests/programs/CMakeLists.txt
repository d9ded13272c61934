# Tests of the historical programs (asm/programs/) against the native models.

# The Jacobian program (asm/programs/jacobian.mas) against its 40-bit model.
maniac_test(jacobian_program_tests jacobian_program_test.cpp)
target_link_libraries(jacobian_program_tests PRIVATE maniac_programs)
maniac_test(neighbour_program_tests neighbour_program_test.cpp)
target_link_libraries(neighbour_program_tests PRIVATE maniac_commands)

# The monitor on a historical program: break at the end of a cycle, check E1
# and E2 against traces/problem1.trace, save, restore and go on.
add_test(NAME monitor.neighbour_program
         COMMAND ${CMAKE_COMMAND} -DMANIAC=$<TARGET_FILE:maniac> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/monitor/neighbour_cycles.mon
                 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/monitor-neighbour -P ${CMAKE_CURRENT_SOURCE_DIR}/monitor/run_monitor.cmake)
set_tests_properties(monitor.neighbour_program PROPERTIES ENVIRONMENT "MANIAC_HOME=${PROJECT_SOURCE_DIR}")

# The tight neighbour program (asm/programs/neighbour_tight.mas) against its 40-bit twin.
maniac_test(neighbour_tight_tests neighbour_tight_test.cpp)
target_link_libraries(neighbour_tight_tests PRIVATE maniac_programs)

# The Metropolis program (asm/programs/metropolis.mas) against its 40-bit model and the double reference.
maniac_test(metropolis_program_tests metropolis_test.cpp)
target_link_libraries(metropolis_program_tests PRIVATE maniac_programs)

# `maniac printout`'s decoder on real runs of the programs, against their models.
maniac_test(printout_program_tests printout_test.cpp)
target_link_libraries(printout_program_tests PRIVATE maniac_programs)

# `maniac printout` refuses a Jacobian printout without --points (its dump is unmarked) and reads it with them.
add_test(NAME programs.printout_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/printout_cli_test.sh $<TARGET_FILE:maniac>)
set_tests_properties(programs.printout_cli PROPERTIES ENVIRONMENT "MANIAC_HOME=${PROJECT_SOURCE_DIR}")

# Each program's picture frame from its scene.
maniac_test(picture_frame_tests picture_frame_test.cpp)
target_link_libraries(picture_frame_tests PRIVATE maniac_programs)
