# gaigen as other projects use it (cmake/package.cmake, examples/consumer):
# installed into a scratch prefix, and as the Debian package unpacked into a
# scratch root, each time with the consumer example configured, built and run
# against it; and gaigen_add_algebra's bad input. Each builds only the small
# consumer (seconds), with this tree's built gaigen.
set(pkg_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(consumer ${PROJECT_SOURCE_DIR}/examples/consumer)
set(common -DBUILD_DIR=${CMAKE_BINARY_DIR} -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER})
add_test(NAME package.consumer_install
  COMMAND ${CMAKE_COMMAND} ${common} -DMODE=install -DSOURCE=${consumer} -DWORK=${pkg_work}/install
          -DEXPECTED=${consumer}/expected.txt -DEXPECTED_PROFILED=${consumer}/expected_profiled.txt
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_check.cmake)
add_test(NAME package.consumer_deb
  COMMAND ${CMAKE_COMMAND} ${common} -DMODE=deb -DSOURCE=${consumer} -DWORK=${pkg_work}/deb -DCPACK=${CMAKE_CPACK_COMMAND}
          -DEXPECTED=${consumer}/expected.txt -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_check.cmake)
add_test(NAME package.bad_usage
  COMMAND ${CMAKE_COMMAND} ${common} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/bad -DWORK=${pkg_work}/bad
          -P ${CMAKE_CURRENT_SOURCE_DIR}/bad_usage_check.cmake)
set_tests_properties(package.consumer_install package.consumer_deb package.bad_usage PROPERTIES LABELS package TIMEOUT 300)
