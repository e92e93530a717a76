# The differential conformance suite of issue 3: each programs/NAME.c is a
# plain C program written against GL/osmesa.h and GL/gl.h. It is built twice,
# NAME_mesa against Mesa's libOSMesa (the oracle, test-only) and
# NAME_candela against libcandela-gl; one CTest test per declared case runs
# both and compares their outputs (compare_images, thresholds.hpp).
#
# A program declares, in lines of its own source:
#   // conformance-class: filled|lines|points|exact|text
#   // conformance-case: WIDTHxHEIGHT [VARIANT]        (one line per case)
# Test names are conformance.NAME.WIDTHxHEIGHT[.VARIANT]; outputs go to
# <build>/tests/conformance/out/, failure panels to out/failures/.

# Mesa is the oracle: without it the suite cannot say anything, so the
# configure step stops instead of skipping the suite.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
if(OSMESA_FOUND)
  set(conformance_osmesa PkgConfig::OSMESA)
else()
  find_library(OSMESA_LIBRARY NAMES OSMesa)
  find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
  if(NOT OSMESA_LIBRARY OR NOT OSMESA_INCLUDE_DIR)
    message(FATAL_ERROR
      "tests/conformance needs Mesa's libOSMesa (the reference renderer) and GL/osmesa.h, "
      "and neither pkg-config osmesa nor find_library found it. Install it with "
      "scripts/install-deps.sh (Debian: libosmesa6-dev).")
  endif()
  set(conformance_osmesa ${OSMESA_LIBRARY})
endif()

# The programs are C: the C subset of the project's warnings.
add_library(conformance_c_warnings INTERFACE)
target_compile_options(conformance_c_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wno-unused-parameter $<$<BOOL:${CANDELA_WERROR}>:-Werror>)

add_executable(compare_images compare_images.cpp)
target_link_libraries(compare_images PRIVATE candela candela_build_flags)
target_include_directories(compare_images PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The shared C helper, compiled once per side (it calls GL and OSMesa).
set(harness_sources ${CMAKE_CURRENT_SOURCE_DIR}/programs/harness.c)
# The sanitizer build (CANDELA_SANITIZE) runs every case's Candela program
# under ASan + UBSan and checks that it exits 0 with an output, without the
# Mesa side: the comparison itself is the release build's job in the same
# CI run (`make test`), its result does not depend on the instrumentation,
# and skipping Mesa there halves the sanitizer job (no oracle programs to
# build, no llvmpipe start-up per case).
if(CANDELA_SANITIZE)
  set(CONFORMANCE_COMPARE OFF)
else()
  set(CONFORMANCE_COMPARE ON)
endif()

add_library(conformance_harness_mesa STATIC ${harness_sources})
add_library(conformance_harness_candela STATIC ${harness_sources})
foreach(side mesa candela)
  target_include_directories(conformance_harness_${side} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/programs)
  target_link_libraries(conformance_harness_${side} PUBLIC PNG::PNG Threads::Threads
                        PRIVATE conformance_c_warnings)
endforeach()
# Mesa's GLU is the oracle of the glu_* programs; Candela's GLU is part of
# libcandela-gl.
find_library(CONFORMANCE_GLU_LIBRARY NAMES GLU)
if(NOT CONFORMANCE_GLU_LIBRARY)
  message(FATAL_ERROR "tests/conformance needs Mesa's libGLU as the oracle of the GLU programs. "
                      "Install it with scripts/install-deps.sh (Debian: libglu1-mesa-dev).")
endif()
target_link_libraries(conformance_harness_mesa PUBLIC ${conformance_osmesa} ${CONFORMANCE_GLU_LIBRARY})

# Candela's side: see README.md for why the stubs come after candela-gl.
find_path(CONFORMANCE_GL_INCLUDE_DIR GL/gl.h REQUIRED)
set(missing_c ${CMAKE_CURRENT_BINARY_DIR}/missing_entry_points.c)
add_custom_command(OUTPUT ${missing_c}
  COMMAND ${CMAKE_COMMAND} -DGL_H=${CONFORMANCE_GL_INCLUDE_DIR}/GL/gl.h
          -DOSMESA_H=${CONFORMANCE_GL_INCLUDE_DIR}/GL/osmesa.h -DOUTPUT=${missing_c}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/missing_entry_points.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/missing_entry_points.cmake
  COMMENT "Stubs for the GL entry points Candela does not export yet")
add_library(conformance_missing_entry_points SHARED ${missing_c})
# Mesa's side is never instrumented (llvmpipe under ASan only reports Mesa's
# own leaks); Candela's side carries the sanitizer flags of the build.
target_link_libraries(conformance_harness_candela PUBLIC candela-gl conformance_missing_entry_points
  PRIVATE candela_sanitize)

set(conformance_out ${CMAKE_CURRENT_BINARY_DIR}/out)
file(GLOB conformance_programs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/programs/*.c)
list(FILTER conformance_programs EXCLUDE REGEX "/harness\\.c$")

foreach(source ${conformance_programs})
  get_filename_component(name ${source} NAME_WE)
  file(STRINGS ${source} class_lines REGEX "^// conformance-class: ")
  file(STRINGS ${source} case_lines REGEX "^// conformance-case: ")
  if(NOT class_lines OR NOT case_lines)
    message(FATAL_ERROR "${source}: declare '// conformance-class:' and at least one "
                        "'// conformance-case:'")
  endif()
  string(REGEX REPLACE "^// conformance-class: *([a-z]+).*" "\\1" class "${class_lines}")
  set(ext png)
  if(class STREQUAL "text")
    set(ext txt)
  endif()

  set(mesa_exe "")
  if(CONFORMANCE_COMPARE)
    add_executable(${name}_mesa ${source})
    target_link_libraries(${name}_mesa PRIVATE conformance_harness_mesa conformance_c_warnings m)
    # Lets a program work around a known Mesa bug on the oracle side only
    # (each use says which bug and why the workaround keeps the test honest).
    target_compile_definitions(${name}_mesa PRIVATE CONFORMANCE_ORACLE_IS_MESA=1)
    set(mesa_exe $<TARGET_FILE:${name}_mesa>)
  endif()
  add_executable(${name}_candela ${source})
  target_link_libraries(${name}_candela PRIVATE conformance_harness_candela conformance_c_warnings
                        candela_sanitize m)

  foreach(case_line ${case_lines})
    string(REGEX REPLACE "^// conformance-case: *" "" case "${case_line}")
    string(REPLACE " " ";" case_args "${case}")
    list(GET case_args 0 size)
    list(LENGTH case_args n_args)
    set(variant default)
    set(case_name ${name}.${size})
    if(n_args GREATER 1)
      list(GET case_args 1 variant)
      set(case_name ${case_name}.${variant})
    endif()
    add_test(NAME conformance.${case_name}
             COMMAND ${CMAKE_COMMAND}
                     -DMESA_EXE=${mesa_exe}
                     -DCANDELA_EXE=$<TARGET_FILE:${name}_candela>
                     -DCOMPARE_EXE=$<TARGET_FILE:compare_images>
                     -DOUT_DIR=${conformance_out} -DCASE=${case_name} -DSIZE=${size}
                     -DVARIANT=${variant} -DCLASS=${class} -DEXT=${ext}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
    set_tests_properties(conformance.${case_name} PROPERTIES
      ENVIRONMENT "GALLIUM_DRIVER=llvmpipe;LP_NUM_THREADS=1" TIMEOUT 60 LABELS conformance)
  endforeach()
endforeach()

# The comparison can fail (an assertion that cannot fail proves nothing).
if(CONFORMANCE_COMPARE)
add_test(NAME conformance.self_check
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:clear_color_mesa>
                 -DCOMPARE_EXE=$<TARGET_FILE:compare_images> -DOUT_DIR=${conformance_out}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/self_check.cmake)
set_tests_properties(conformance.self_check PROPERTIES
  ENVIRONMENT "GALLIUM_DRIVER=llvmpipe;LP_NUM_THREADS=1" LABELS conformance)

# Known differences from Mesa, expected to fail until fixed.
include(${CMAKE_CURRENT_SOURCE_DIR}/known_differences.cmake)
endif()

# ---- GLUT programs (issue 5) ----------------------------------------------
# Each examples/glut/NAME.c is a textbook GLUT program, built twice: against
# libcandela-glut, and against the same GLUT sources compiled over Mesa's
# OSMesa and libGLU (glut_over_mesa; the GLUT layer is written on the public
# OSMesa/GL API only, so it is the same on both sides and the comparison is
# of the GL underneath). A program declares
#   // conformance-class: filled|lines|points|exact
#   // glut-case: NAME FRAMES [KEYS]        (one line per case)
# and each case runs both builds with CANDELA_GLUT_FRAMES / _KEYS /
# _OUTPUT set, then compares the last frames. Tests are
# conformance.glut.PROGRAM.NAME.
file(GLOB glut_adapter_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/glut/*.cpp)
if(CONFORMANCE_COMPARE)
add_library(glut_over_mesa STATIC ${glut_adapter_sources} ${CANDELA_GLUT_FONT_DATA}
  ${PROJECT_SOURCE_DIR}/src/core/png_io.cpp ${PROJECT_SOURCE_DIR}/src/core/file_io.cpp)
add_dependencies(glut_over_mesa candela-glut-font-data)
target_include_directories(glut_over_mesa PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/include)
# Never instrumented, like the rest of Mesa's side: it is the oracle.
target_link_libraries(glut_over_mesa PUBLIC ${conformance_osmesa} ${CONFORMANCE_GLU_LIBRARY}
  PNG::PNG Threads::Threads)
endif()

file(GLOB conformance_glut_programs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/glut/*.c)
foreach(source ${conformance_glut_programs})
  get_filename_component(name ${source} NAME_WE)
  file(STRINGS ${source} class_lines REGEX "^// conformance-class: ")
  file(STRINGS ${source} case_lines REGEX "^// glut-case: ")
  if(NOT class_lines OR NOT case_lines)
    message(FATAL_ERROR "${source}: declare '// conformance-class:' and at least one '// glut-case:'")
  endif()
  string(REGEX REPLACE "^// conformance-class: *([a-z]+).*" "\\1" class "${class_lines}")
  set(mesa_exe "")
  if(CONFORMANCE_COMPARE)
    add_executable(glut_${name}_mesa ${source})
    target_link_libraries(glut_${name}_mesa PRIVATE glut_over_mesa conformance_c_warnings m)
    set(mesa_exe $<TARGET_FILE:glut_${name}_mesa>)
  endif()
  add_executable(glut_${name}_candela ${source})
  target_link_libraries(glut_${name}_candela PRIVATE candela-glut conformance_c_warnings
                        candela_sanitize m)
  foreach(case_line ${case_lines})
    string(REGEX REPLACE "^// glut-case: *" "" case "${case_line}")
    string(REPLACE " " ";" case_args "${case}")
    list(GET case_args 0 case_name)
    list(GET case_args 1 frames)
    set(keys "")
    list(LENGTH case_args n_args)
    if(n_args GREATER 2)
      list(GET case_args 2 keys)
    endif()
    add_test(NAME conformance.glut.${name}.${case_name}
             COMMAND ${CMAKE_COMMAND}
                     -DMESA_EXE=${mesa_exe}
                     -DCANDELA_EXE=$<TARGET_FILE:glut_${name}_candela>
                     -DCOMPARE_EXE=$<TARGET_FILE:compare_images>
                     -DOUT_DIR=${conformance_out} -DCASE=glut.${name}.${case_name}
                     -DFRAMES=${frames} -DKEYS=${keys} -DCLASS=${class}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_glut_case.cmake)
    set_tests_properties(conformance.glut.${name}.${case_name} PROPERTIES
      ENVIRONMENT "GALLIUM_DRIVER=llvmpipe;LP_NUM_THREADS=1" TIMEOUT 60 LABELS conformance)
  endforeach()
endforeach()
