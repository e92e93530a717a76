include(GoogleTest)

# gtest and the standard headers the tests use, parsed once per binary
# instead of once per file: parsing gtest.h alone is about 1.7 s of CPU per
# file, and there are some 90 test files in each of CI's two builds.
function(candela_precompile_test_headers target)
  target_precompile_headers(${target} PRIVATE <gtest/gtest.h> <algorithm> <array>
    <cmath> <cstdint> <cstring> <limits> <random> <string> <vector>)
endfunction()

# One gtest binary per source folder, mirroring src/.
function(candela_add_test_binary name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT sources)
    message(STATUS "tests/${folder}: no tests yet")
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE candela GTest::gtest_main candela_build_flags)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  candela_precompile_test_headers(${name})
  set_target_properties(${name} PROPERTIES CANDELA_TEST_CODE ON)  # cmake/CandelaOptions.cmake
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

candela_add_test_binary(core_tests core)
candela_add_test_binary(raster_tests raster)
candela_add_test_binary(geom_tests geom)
candela_add_test_binary(shade_tests shade)
candela_add_test_binary(pipeline_tests pipeline)
candela_add_test_binary(gl_tests gl)
if(TARGET gl_tests)
  # The library's objects, not the shared library: the tests call gl::
  # internals, which the shared library hides.
  target_link_libraries(gl_tests PRIVATE candela-gl-objects)
endif()
candela_add_test_binary(scene_tests scene)
if(TARGET scene_tests)
  target_link_libraries(scene_tests PRIVATE candela-scene)
  target_compile_definitions(scene_tests PRIVATE
    CANDELA_EXAMPLE_SCENES="${PROJECT_SOURCE_DIR}/examples/scenes")
endif()
candela_add_test_binary(gi_tests gi)
if(TARGET gi_tests)
  target_link_libraries(gi_tests PRIVATE candela-raytrace candela-radiosity)
endif()
candela_add_test_binary(glut_tests glut)
if(TARGET glut_tests)
  target_link_libraries(glut_tests PRIVATE candela-glut-objects candela-gl)
  # tests/glut/glut_programs_test.cpp runs the GLUT programs of
  # tests/glut/programs/ as a user would: built against libcandela-glut.
  # Plus one conformance program, every GLUT object, whose image is checked
  # here too (one source, not a copy).
  file(GLOB glut_programs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glut/programs/*.c)
  list(APPEND glut_programs ${PROJECT_SOURCE_DIR}/examples/glut/glut_objects.c)
  foreach(source ${glut_programs})
    get_filename_component(name ${source} NAME_WE)
    add_executable(glut_program_${name} ${source})
    set_target_properties(glut_program_${name} PROPERTIES OUTPUT_NAME ${name}
      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/glut_programs)
    target_link_libraries(glut_program_${name} PRIVATE candela-glut candela_sanitize m)
    add_dependencies(glut_tests glut_program_${name})
  endforeach()
  target_compile_definitions(glut_tests PRIVATE
    CANDELA_GLUT_PROGRAMS="${CMAKE_CURRENT_BINARY_DIR}/glut_programs")
endif()
add_subdirectory(apps)
if(TARGET sphere_shading)
  add_subdirectory(examples)
endif()
add_subdirectory(conformance)

# The installed package works for an outside program. Not in the sanitizer
# build: the consumer is an ordinary, uninstrumented program.
if(NOT CANDELA_SANITIZE)
  add_test(NAME install.relocated_prefix
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh ${PROJECT_BINARY_DIR})
  # Mesa-built programs on Candela through the drop-in folder: three of the
  # conformance suite's Mesa builds (plain -lOSMesa -lGLU binaries), a
  # PyOpenGL program and a freeglut-linked GLUT program, against Mesa.
  set(dropin_programs)
  foreach(entry "light_all_types|128x128|all|filled" "glu_quadrics|160x120|smooth|filled"
                "texture_filters|96x72|linear_mipmap_linear|filled")
    string(REPLACE "|" ";" fields "${entry}")
    list(GET fields 0 program)
    list(POP_FRONT fields)
    string(REPLACE ";" "|" rest "${fields}")
    list(APPEND dropin_programs "$<TARGET_FILE:${program}_mesa>|${rest}")
  endforeach()
  add_test(NAME install.dropin_mesa_clients
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/check_dropin.sh ${PROJECT_BINARY_DIR}
                   $<TARGET_FILE:compare_images> ${dropin_programs})
  set_tests_properties(install.relocated_prefix install.dropin_mesa_clients PROPERTIES
    TIMEOUT 300 LABELS install)
endif()
# tests/gl/entry_points_test.cpp compares the entry-point table with the
# shared library's dynamic symbols.
if(TARGET gl_tests)
  add_dependencies(gl_tests candela-gl)
  target_compile_definitions(gl_tests PRIVATE CANDELA_GL_LIBRARY="$<TARGET_FILE:candela-gl>")
  # tests/gl/advertised_api_test.cpp reads the Khronos headers' function lists.
  find_path(CANDELA_KHRONOS_GL_INCLUDE_DIR GL/glext.h REQUIRED)
  target_compile_definitions(gl_tests PRIVATE
    CANDELA_KHRONOS_GL_H="${CANDELA_KHRONOS_GL_INCLUDE_DIR}/GL/gl.h"
    CANDELA_KHRONOS_GLEXT_H="${CANDELA_KHRONOS_GL_INCLUDE_DIR}/GL/glext.h")
  target_link_libraries(gl_tests PRIVATE ${CMAKE_DL_LIBS})
endif()
