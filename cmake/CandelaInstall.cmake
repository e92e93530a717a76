# Install: headers under <prefix>/include/candela, libcandela, a pkg-config
# file and a CMake package, so both `pkg-config --cflags --libs candela` and
# `find_package(Candela)` work (DESIGN.md, "Build and install").
include(CMakePackageConfigHelpers)

# Relocatable and runnable as installed (DESIGN.md, "Build and install"):
# the libraries find each other beside themselves and the command finds them
# from bin/, through relative RUNPATHs, so a prefix works wherever it is
# unpacked or moved, with no LD_LIBRARY_PATH.
file(RELATIVE_PATH candela_bin_to_lib /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(candela candela-gl candela-glut PROPERTIES INSTALL_RPATH "$ORIGIN")
set_target_properties(candela_cli PROPERTIES INSTALL_RPATH "$ORIGIN/${candela_bin_to_lib}")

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

# The drop-in folder (DESIGN.md, "Drop-in folder"): the file names that
# programs built against Mesa's OSMesa, glvnd's libGL, Mesa's GLU and
# freeglut ask the dynamic loader for, each a relative link to the Candela
# library that implements it, so `LD_LIBRARY_PATH=<libdir>/candela/dropin`
# runs them on Candela unchanged (docs/drop-in.md). The libraries' own
# sonames are linked there too: a library loaded through a link takes
# $ORIGIN from the link's folder, and finds its dependencies there.
# libGLU.so and libglut.so are there for PyOpenGL, which asks for the
# unversioned names first.
set(candela_dropin_dir ${PROJECT_BINARY_DIR}/dropin)
file(MAKE_DIRECTORY ${candela_dropin_dir})
set(candela_dropin_links
  "libOSMesa.so|candela-gl" "libOSMesa.so.8|candela-gl" "libGL.so.1|candela-gl"
  "libGLU.so.1|candela-gl" "libGLU.so|candela-gl"
  "libglut.so.3|candela-glut" "libglut.so.3.12|candela-glut" "libglut.so|candela-glut"
  "libcandela.so.${PROJECT_VERSION_MAJOR}|candela"
  "libcandela-gl.so.${PROJECT_VERSION_MAJOR}|candela-gl"
  "libcandela-glut.so.${PROJECT_VERSION_MAJOR}|candela-glut")
set(candela_dropin_files)
foreach(entry ${candela_dropin_links})
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 link_name)
  list(GET fields 1 library)
  file(CREATE_LINK ../../lib${library}.so.${PROJECT_VERSION_MAJOR}
       ${candela_dropin_dir}/${link_name} SYMBOLIC)
  list(APPEND candela_dropin_files ${candela_dropin_dir}/${link_name})
endforeach()
install(FILES ${candela_dropin_files} DESTINATION ${CMAKE_INSTALL_LIBDIR}/candela/dropin)
