# The recipes the docs give, run as written: each command's output must be
# the one shown (tests/docs/recipe_test.sh).
foreach(doc README.md docs/programs.md)
  string(REPLACE "/" "." name "${doc}")
  add_test(NAME docs.recipe.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/recipe_test.sh ${PROJECT_SOURCE_DIR}/${doc} $<TARGET_FILE:maniac>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/recipe-${name})
  set_tests_properties(docs.recipe.${name} PROPERTIES ENVIRONMENT "MANIAC_HOME=${PROJECT_SOURCE_DIR}")
endforeach()

# An unwritable --out: one plain line naming it, before any run (maniac_cli_test: tests/emulator).
set(cli ${PROJECT_SOURCE_DIR}/tests/emulator/cli)
maniac_cli_test(reproduce_unwritable_out 1
  "^maniac reproduce: cannot write the folder /nonexistent-maniac/x: the folder /nonexistent-maniac does not exist \\(expected a new folder inside an existing one: make /nonexistent-maniac first\\) $"
  reproduce --out /nonexistent-maniac/x)

# Every command's --help has an example line (the table in sim/app/app.cpp, or the command's own footer).
add_test(NAME docs.help_examples COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/help_test.sh $<TARGET_FILE:maniac>)

# `maniac run`: standard output holds the printer's output alone (sum.img prints
# one word), the run's report goes to standard error; with --printer-out,
# standard output stays empty.
add_test(NAME cli.run_printer_alone_on_stdout
         COMMAND sh -c "out=$(\"$1\" run \"$2\" 2> err.txt) && [ \"$out\" = 00000000000003 ] && grep -q '^stopped: halt at 0002 R' err.txt && \
out=$(\"$1\" run \"$2\" --printer-out printed.txt 2> /dev/null) && [ -z \"$out\" ] && [ \"$(cat printed.txt)\" = 00000000000003 ]"
                 sh $<TARGET_FILE:maniac> ${cli}/sum.img
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
