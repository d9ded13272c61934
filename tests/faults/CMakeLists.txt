# The fault catalogue (cases.sh): signals at chosen points, full disk
# (/dev/full), unwritable stdout and stderr, endless inputs (/dev/zero, a
# pipe), threads that cannot be made, memory and file-size limits. One ctest
# per case, each under `timeout -s KILL` so that a hang fails it.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/cases.sh fault_cases REGEX "^case_[a-z0-9_]+\\(\\)")
# Cases that run `maniac reproduce` whole (twice: 22 s on a loaded machine)
# or many commands get 120 s; every other case 30 s.
set(slow_fault_cases reproduce_killed_while_writing reproduce_file_size_limit_keeps_the_old_report stderr_full_every_command)
foreach(line IN LISTS fault_cases)
  string(REGEX REPLACE "^case_([a-z0-9_]+)\\(\\).*" "\\1" name "${line}")
  set(seconds 30)
  if(name IN_LIST slow_fault_cases)
    set(seconds 120)
  endif()
  math(EXPR ctest_seconds "${seconds} + 10")
  add_test(NAME fault.${name}
           COMMAND timeout -s KILL ${seconds} bash ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh ${name} $<TARGET_FILE:maniac>
                   ${CMAKE_CURRENT_BINARY_DIR}/work-${name})
  set_tests_properties(fault.${name} PROPERTIES LABELS faults TIMEOUT ${ctest_seconds})
endforeach()
