# gaigen for other projects: `cmake --install build --prefix P` installs the
# generator, its docs and the CMake package (find_package(gaigen 1.0):
# gaigen::gaigen and gaigen_add_algebra); `cpack -G DEB` in build/ packs the
# same files as a Debian package. Only gaigen installs: the ray tracer and
# the benchmarks are this project's own.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(GAIGEN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/gaigen)
install(TARGETS gaigen EXPORT gaigenTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT gaigenTargets NAMESPACE gaigen:: DESTINATION ${GAIGEN_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/gaigenConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/gaigenConfig.cmake INSTALL_DESTINATION ${GAIGEN_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/gaigenConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/gaigenConfig.cmake ${PROJECT_BINARY_DIR}/cmake/gaigenConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/GaigenAddAlgebra.cmake
        DESTINATION ${GAIGEN_INSTALL_CMAKEDIR})
install(FILES ${PROJECT_SOURCE_DIR}/docs/spec-format.md ${PROJECT_SOURCE_DIR}/docs/profile-format.md
              ${PROJECT_SOURCE_DIR}/docs/tutorial.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/gaigen)

# The Debian package (CPack): gaigen_VERSION_amd64.deb. Its shared-library
# dependencies come from dpkg-shlibdeps (dpkg-dev); gaigen_add_algebra needs
# CMake and a C++20 compiler.
set(CPACK_PACKAGE_NAME gaigen)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "five-models <five-models@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Geometric algebra code generator: exact specialized C++ from an algebra spec")
set(CPACK_PACKAGE_DESCRIPTION "gaigen reads an algebra spec (basis, metric, types, functions) and writes a
generic runtime-typed multivector and strongly typed specialized functions with
straight-line code. The CMake package (find_package(gaigen)) runs it at build
time through gaigen_add_algebra().")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "cmake (>= 3.20), g++ (>= 4:12) | clang (>= 1:14)")
include(CPack)
