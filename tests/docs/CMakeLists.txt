# The recipes the docs give, run as written: each command's output must be
# the one shown (tests/docs/recipe_test.sh).
foreach(doc README.md docs/programs.md)
  string(REPLACE "/" "." name "${doc}")
  add_test(NAME docs.recipe.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/recipe_test.sh ${PROJECT_SOURCE_DIR}/${doc} $<TARGET_FILE:maniac>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/recipe-${name})
  set_tests_properties(docs.recipe.${name} PROPERTIES ENVIRONMENT "MANIAC_HOME=${PROJECT_SOURCE_DIR}")
endforeach()
