# Install: headers under <prefix>/include/candela, libcandela, a pkg-config
# file and a CMake package, so both `pkg-config --cflags --libs candela` and
# `find_package(Candela)` work (DESIGN.md, "Build and install").
include(CMakePackageConfigHelpers)

install(TARGETS candela candela-gl candela-glut EXPORT CandelaTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The build-flag targets are link-only interfaces; they carry nothing to
# consumers but must be part of the export set.
install(TARGETS candela_build_flags candela_warnings candela_sanitize EXPORT CandelaTargets)

install(FILES ${PROJECT_SOURCE_DIR}/include/GL/osmesa_candela.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/GL)
foreach(folder core raster geom shade pipeline)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/${folder}
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/candela
    FILES_MATCHING PATTERN "*.hpp")
endforeach()

install(EXPORT CandelaTargets NAMESPACE Candela::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Candela)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/CandelaConfig.cmake.in
  ${PROJECT_BINARY_DIR}/CandelaConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Candela)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/CandelaConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/CandelaConfig.cmake ${PROJECT_BINARY_DIR}/CandelaConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Candela)

configure_file(${PROJECT_SOURCE_DIR}/cmake/candela.pc.in ${PROJECT_BINARY_DIR}/candela.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/candela.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
configure_file(${PROJECT_SOURCE_DIR}/cmake/candela-gl.pc.in ${PROJECT_BINARY_DIR}/candela-gl.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/candela-gl.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
configure_file(${PROJECT_SOURCE_DIR}/cmake/candela-glut.pc.in ${PROJECT_BINARY_DIR}/candela-glut.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/candela-glut.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
