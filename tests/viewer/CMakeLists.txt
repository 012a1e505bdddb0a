# The viewer (rtview) and the generator's window (gaigen-ui): their logic with
# GoogleTest, and the windows themselves in a real X server (with_xvfb.sh
# starts an Xvfb of their own; without one they are skipped, saying why).
set(viewer_out ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${viewer_out})
set(viewer_defs
  RT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/raytracer/data"
  PROJECT_DIR="${PROJECT_SOURCE_DIR}"
  VIEWER_TEST_OUT="${viewer_out}"
  RAYTRACE_EXE="$<TARGET_FILE:raytrace>"
  GAIGEN_EXE="$<TARGET_FILE:gaigen>")

add_executable(viewer_logic_tests test_session.cpp test_spec_document.cpp)
target_link_libraries(viewer_logic_tests PRIVATE rtview_session gaigen_ui_doc GTest::gtest_main)
target_compile_definitions(viewer_logic_tests PRIVATE ${viewer_defs})
add_dependencies(viewer_logic_tests raytrace gaigen rt_textures)
gtest_discover_tests(viewer_logic_tests TEST_PREFIX viewer. DISCOVERY_TIMEOUT 30 PROPERTIES LABELS viewer)

add_executable(viewer_window_tests test_windows.cpp)
target_link_libraries(viewer_window_tests PRIVATE rtview_window gaigen_ui_window GTest::gtest_main)
target_compile_definitions(viewer_window_tests PRIVATE ${viewer_defs})
add_dependencies(viewer_window_tests raytrace gaigen rt_textures)
set(with_xvfb ${CMAKE_CURRENT_SOURCE_DIR}/with_xvfb.sh)
add_test(NAME viewer_windows COMMAND ${with_xvfb} $<TARGET_FILE:viewer_window_tests>)
set_tests_properties(viewer_windows PROPERTIES LABELS "viewer;x11" SKIP_RETURN_CODE 77 TIMEOUT 300)

# Screenshots of the running programs (xwd, converted by xwd2png): not blank.
add_executable(xwd2png xwd2png.cpp)
target_link_libraries(xwd2png PRIVATE rt_assets)
add_test(NAME viewer_screenshot_rtview
  COMMAND ${with_xvfb} ${CMAKE_CURRENT_SOURCE_DIR}/screenshot.sh ${viewer_out}/rtview.png $<TARGET_FILE:xwd2png>
          $<TARGET_FILE:rtview> ${PROJECT_SOURCE_DIR}/tests/raytracer/data/small.scene --size 128x96 --threads 2
          --save-when-done ${viewer_out}/rtview-render.png --inspect 64,60)
add_test(NAME viewer_screenshot_gaigen_ui
  COMMAND ${with_xvfb} ${CMAKE_CURRENT_SOURCE_DIR}/screenshot.sh ${viewer_out}/gaigen-ui.png $<TARGET_FILE:xwd2png>
          $<TARGET_FILE:gaigen-ui> ${PROJECT_SOURCE_DIR}/algebras/e3ga.gaspec --out ${viewer_out}/gaigen-ui-code
          --generate)
set_tests_properties(viewer_screenshot_rtview viewer_screenshot_gaigen_ui PROPERTIES
  LABELS "viewer;x11" SKIP_RETURN_CODE 77 TIMEOUT 120)
# A scene with an error: rtview shows the dialog and keeps running (the
# window tests check the dialog; this checks the program does not exit).
add_test(NAME viewer_rtview_bad_scene_keeps_running
  COMMAND ${with_xvfb} ${CMAKE_CURRENT_SOURCE_DIR}/keeps_running.sh $<TARGET_FILE:rtview>
          ${PROJECT_SOURCE_DIR}/tests/raytracer/data/bad-keyword.scene)
set_tests_properties(viewer_rtview_bad_scene_keeps_running PROPERTIES LABELS "viewer;x11" SKIP_RETURN_CODE 77 TIMEOUT 60)
