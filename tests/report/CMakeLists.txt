# `maniac reproduce` (sim/report/): the report on a few cycles, its files, and
# its tables against the golden traces in traces/.
maniac_test(report_tests report_test.cpp)
target_link_libraries(report_tests PRIVATE maniac_report)
maniac_test(report_pool_tests pool_test.cpp)
target_link_libraries(report_pool_tests PRIVATE maniac_report)
