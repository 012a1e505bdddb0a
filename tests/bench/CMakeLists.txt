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
