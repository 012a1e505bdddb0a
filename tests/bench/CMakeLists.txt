# figure4 --quick on the small scene, over every rt-* executable built: every
# JSON key of every row, with sane values (bench/figure4.cpp), and the plot.
add_test(NAME figure4.quick
  COMMAND ${CMAKE_COMMAND} -DFIGURE4=$<TARGET_FILE:figure4> -DSCENE=${PROJECT_SOURCE_DIR}/tests/raytracer/data/small.scene
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/figure4 -P ${CMAKE_CURRENT_SOURCE_DIR}/figure4_check.cmake)
set_tests_properties(figure4.quick PROPERTIES TIMEOUT 120)

# scripts/instruction_counts.py (callgrind) on the small scene for a few
# configurations: the counts, their split and the report.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME figure4.instruction_counts
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/instruction_counts_check.py ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE_DIR:figure4> ${CMAKE_CURRENT_BINARY_DIR}/instruction_counts)
set_tests_properties(figure4.instruction_counts PROPERTIES TIMEOUT 300)

# Our side of bench/klein/ (built only with KLEIN_DIR) without klein: the
# float functions of its spec against the reference, and its compositions
# against 3D linear algebra.
gaigen_add_algebra(TARGET pga_klein SPEC ${PROJECT_SOURCE_DIR}/bench/klein/pga_klein.gaspec FLOATS float)
target_compile_options(pga_klein PRIVATE ${GAIGEN_TESTS_COMPILE_OPTIONS})
add_executable(klein_ours_test klein_ours_test.cpp)
target_include_directories(klein_ours_test PRIVATE ${PROJECT_SOURCE_DIR}/bench/klein ${PROJECT_SOURCE_DIR}/tests/gaigen)
target_compile_options(klein_ours_test PRIVATE ${GAIGEN_TESTS_COMPILE_OPTIONS})
target_link_libraries(klein_ours_test PRIVATE pga_klein gaigen_reference GTest::gtest_main)
gtest_discover_tests(klein_ours_test)
