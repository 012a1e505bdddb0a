# gaigen-ui: the generator's window (docs/viewer.md). gaigen_ui_doc is its
# logic without FLTK (tests/viewer tests it); gaigen_ui_window the widgets.
add_library(gaigen_ui_doc STATIC spec_document.cpp)
target_include_directories(gaigen_ui_doc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaigen_ui_doc PUBLIC gaigen_core)
add_library(gaigen_ui_window STATIC window.cpp)
target_link_libraries(gaigen_ui_window PUBLIC gaigen_ui_doc fltk_plain)
add_executable(gaigen-ui main.cpp)
target_link_libraries(gaigen-ui PRIVATE gaigen_ui_window five_models_fltk five_models_command)
