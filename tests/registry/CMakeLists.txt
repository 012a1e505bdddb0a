# The registry (raytracer/models/registry.cmake) is the one list of models:
# no code file outside a model's own names it but the registry and at most one
# test (model_mentions.py says which files do).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME registry.model_mentions
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/model_mentions.py ${PROJECT_SOURCE_DIR})
set_tests_properties(registry.model_mentions PROPERTIES LABELS registry)
