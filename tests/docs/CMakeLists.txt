# docs/models.md's tables are generated from the model headers by
# scripts/model_loc.py; this fails when they no longer match the code
# (regenerate with: python3 scripts/model_loc.py --write docs/models.md).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME docs.models_loc
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/model_loc.py --check ${PROJECT_SOURCE_DIR}/docs/models.md)
set_tests_properties(docs.models_loc PROPERTIES LABELS docs)
# docs/tutorial.md: every code block is the consumer example's real code
# (verbatim excerpts) or commands that tests/package runs.
add_test(NAME docs.tutorial
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_tutorial.py ${PROJECT_SOURCE_DIR} docs/tutorial.md)
set_tests_properties(docs.tutorial PROPERTIES LABELS docs)
