# FLTK for the two windows, rtview (raytracer/viewer) and gaigen-ui
# (gaigen/ui): fltk_plain, FLTK itself, and five_models_fltk, what both use
# of it beyond their widgets (display.hpp).
# fltk_plain links libfltk.so itself: Debian's fltk_SHARED target also names
# the X libraries' development links (libXinerama.so, ...), which no package
# libfltk1.3-dev depends on provides, and libfltk.so brings its own.
find_library(FLTK_SHARED_LIBRARY fltk REQUIRED)
add_library(fltk_plain INTERFACE)
target_link_libraries(fltk_plain INTERFACE ${FLTK_SHARED_LIBRARY})
target_include_directories(fltk_plain SYSTEM INTERFACE ${FLTK_INCLUDE_DIRS})

add_library(five_models_fltk STATIC display.cpp)
target_include_directories(five_models_fltk PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(five_models_fltk PUBLIC fltk_plain)
