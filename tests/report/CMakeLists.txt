# `maniac reproduce` (sim/report/): the report on a few cycles, its files, and
# its tables against the golden traces in traces/.
maniac_test(report_tests report_test.cpp)
target_link_libraries(report_tests PRIVATE maniac_report)
maniac_test(report_pool_tests pool_test.cpp)
target_link_libraries(report_pool_tests PRIVATE maniac_report)

# --timings: every part of the job, then its necessary work measured in the
# same run and the ratios (maniac_cli_test: tests/emulator).
set(cli ${PROJECT_SOURCE_DIR}/tests/emulator/cli)
maniac_cli_test(reproduce_timings 0
  "robustness reading 12 .*the pictures: Figure 1 .*neighbour: problem1, the emulator's fast loop \\([0-9]+ orders\\).*metropolis: metropolis, the 40-bit model and the double reference .*necessary work: [0-9.]+ s of CPU; the job: [0-9.]+ s of CPU \\([0-9.]+x the necessary\\)"
  reproduce --out rep --cycles 2 --profile maniac --timings)
# The gas pictures in their programs' frames, read back pixel by pixel.
maniac_test(report_gas_tests gas_test.cpp)
target_link_libraries(report_gas_tests PRIVATE maniac_report)
