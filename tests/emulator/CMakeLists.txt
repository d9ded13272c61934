maniac_test(emulator_tests
  word_test.cpp
  order_cases_test.cpp
  reference_differential_test.cpp
  order_semantics_test.cpp
  order_timing_test.cpp
  arithmetic_reference_test.cpp
  self_modifying_test.cpp
  drum_test.cpp
  read_around_test.cpp
  read_around_equivalence_test.cpp
  stop_cells_test.cpp
  read_around_loops_test.cpp
  read_around_lanes_test.cpp
  loops_test.cpp
  semantics_test.cpp
  sensitivity_test.cpp
)
target_link_libraries(emulator_tests PRIVATE maniac_emulator gmpxx gmp)

# Writes cases/orders.txt from the reference model; built with the tests, never run by them.
add_executable(make_order_cases make_order_cases.cpp)
target_link_libraries(make_order_cases PRIVATE maniac_emulator gmpxx gmp)

maniac_test(machine_state_tests state_test.cpp formats_test.cpp profile_test.cpp machine_test.cpp printout_test.cpp trace_test.cpp)
target_link_libraries(machine_state_tests PRIVATE maniac_emulator)

# emulator/files/atomic_file with its own fsync, which sees what is flushed and when.
maniac_test(atomic_file_tests files/atomic_file_test.cpp)
target_link_libraries(atomic_file_tests PRIVATE maniac_files)
# emulator/files/outputs: outputs checked first, written together, a report folder replaced whole; the one reader.
maniac_test(outputs_tests files/outputs_test.cpp)
target_link_libraries(outputs_tests PRIVATE maniac_files)
# emulator/files/text_lines: a printout's 14-digit word read back.
maniac_test(text_lines_tests files/text_lines_test.cpp)
target_link_libraries(text_lines_tests PRIVATE maniac_files)

# `maniac run --checkpoint-every`: killed with SIGKILL and resumed; cut and damaged checkpoints.
maniac_test(run_checkpoint_tests checkpoint_test.cpp)
target_link_libraries(run_checkpoint_tests PRIVATE maniac_emulator)
target_compile_definitions(run_checkpoint_tests PRIVATE MANIAC_BINARY="$<TARGET_FILE:maniac>")
add_dependencies(run_checkpoint_tests maniac)

maniac_test(monitor_tests monitor_test.cpp)
target_link_libraries(monitor_tests PRIVATE maniac_console)

if(MANIAC_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # Emulated orders per host second (docs/performance.md); not a ctest test.
  add_executable(bench_emulator bench_orders.cpp)
  target_link_libraries(bench_emulator PRIVATE maniac_emulator benchmark::benchmark)
  # Switch, computed goto and tail calls on one small loop (docs/performance.md).
  add_executable(bench_dispatch bench_dispatch.cpp)
  target_link_libraries(bench_dispatch PRIVATE maniac_emulator benchmark::benchmark)
endif()

# `maniac run` as a user runs it: exit codes, messages, output files.
set(cli ${CMAKE_CURRENT_SOURCE_DIR}/cli)
function(maniac_cli_test name expect_code regex)
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} -DEXPECT=${expect_code} -DREGEX=${regex}
           -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/cli-${name} -P ${cli}/expect.cmake -- $<TARGET_FILE:maniac> ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "MANIAC_HOME=${PROJECT_SOURCE_DIR}")
endfunction()
maniac_cli_test(run_halts 0 "00000000000003.*stopped: halt at 0002 R" run ${cli}/sum.img)
maniac_cli_test(bad_image 1 "bad.img:3:21: error: line has 3 fields \\(expected ADDRESS WORD, both octal\\)" run ${cli}/bad.img)
maniac_cli_test(order_limit 20 "stopped: order limit at 0000 L" run ${cli}/endless.img --max-orders 1000)
maniac_cli_test(monitor_max_orders 0 "stopped: order limit at 0000 L.*stopped: order limit" monitor ${cli}/endless.img --max-orders 1000 --script ${cli}/endless.mon)
# The heartbeat on a terminal, and Ctrl-C, through the command (a pseudo-terminal by script(1)).
add_test(NAME cli.heartbeat_on_a_terminal COMMAND bash ${cli}/heartbeat_pty.sh $<TARGET_FILE:maniac> ${cli}/endless.img)
maniac_cli_test(time_limit 21 "stopped: time limit.*machine time: 2.000000 s" run ${cli}/endless.img --max-time 2s)
maniac_cli_test(read_around_stop 15 "stopped: read-around fault at 0000 L.*spot 0001 disturbed 16 times" run ${cli}/endless.img --read-around stop --profile ${cli}/weak-spot.toml --max-orders 100000)
maniac_cli_test(bad_option 2 "--read-around: expected off, count, warn, stop or inject" run ${cli}/endless.img --read-around sometimes)
maniac_cli_test(show_profile 0 "time.multiply +645 derived" run --show-profile --profile ias)
maniac_cli_test(unknown_profile 1 "no such profile \\(expected one of: ias, maniac" run ${cli}/sum.img --profile ibm704)
maniac_cli_test(saves_state 0 "stopped: halt" run ${cli}/sum.img --save-state saved.state --printer-out printed.txt)
# --per-pass: a location (the image has no symbols) passed once; a name that is not a symbol is a usage error.
maniac_cli_test(per_pass 0 "passes through 0001R \\(0001 R\\): 1 .*set-up +3 .*after the last +3 " run ${cli}/sum.img --per-pass 0001R)
maniac_cli_test(per_pass_bad_label 2 "--per-pass: expected a label or a location \\(0012, 0012R\\), got unknown symbol \"nosuch\"" run ${cli}/sum.img --per-pass nosuch)
# Output files that cannot be written: a clear message, exit 1, no file and no temporary file left.
maniac_cli_test(output_folder_missing 1 "maniac: cannot write no/such/run.state: the folder no/such does not exist" run ${cli}/sum.img --save-state no/such/run.state)
maniac_cli_test(output_under_a_file 1 "maniac: cannot write .*/sum.img/printed.txt: .*/sum.img is not a folder" run ${cli}/sum.img --printer-out ${cli}/sum.img/printed.txt)
maniac_cli_test(output_is_a_folder 1 "maniac: cannot write \\.: it is a folder" run ${cli}/sum.img --save-state .)
# A full disk: /dev/full is written in place (a device is never replaced) and refuses every byte.
maniac_cli_test(output_disk_full 1 "maniac: cannot write /dev/full: No space left on device" run ${cli}/sum.img --printer-out /dev/full)

# The fast read-around model against the reference on the 1953 programs' own accesses.
maniac_test(read_around_program_tests read_around_programs_test.cpp stop_cells_programs_test.cpp)
target_link_libraries(read_around_program_tests PRIVATE maniac_programs maniac_emulator)

# `maniac run`'s watch (emulator/console/run_watch.hpp): --per-pass and the heartbeat.
maniac_test(run_watch_tests run_watch_test.cpp)
target_link_libraries(run_watch_tests PRIVATE maniac_console)
