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
  "^maniac reproduce: --out /nonexistent-maniac/x: the folder /nonexistent-maniac does not exist \\(expected the report's folder in one that does\\) $"
  reproduce --out /nonexistent-maniac/x)

# Every command's --help has an example line (the table in sim/app/main.cpp, or the command's own footer).
add_test(NAME docs.help_examples COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/help_test.sh $<TARGET_FILE:maniac>)
