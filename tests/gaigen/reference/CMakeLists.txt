# Independent brute-force Clifford-algebra reference used to check gaigen output.
find_package(Threads REQUIRED)
add_library(gaigen_reference STATIC clifford_reference.cpp)
target_include_directories(gaigen_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(gaigen_reference PUBLIC cxx_std_20)
target_link_libraries(gaigen_reference PUBLIC Threads::Threads)

add_executable(gaigen_reference_selftest clifford_reference_selftest.cpp)
target_link_libraries(gaigen_reference_selftest PRIVATE gaigen_reference GTest::gtest_main)
gtest_discover_tests(gaigen_reference_selftest)
