# gl_compare: the same OSMesa C programs built twice, <workload>_mesa against
# Mesa's libOSMesa (never libGL) and <workload>_candela against candela-gl,
# and gl_compare_driver, which runs them side by side (`make bench-compare`).
# Built with the benchmarks, not run by ctest.
find_library(CANDELA_OSMESA_LIBRARY OSMesa)
if(NOT CANDELA_OSMESA_LIBRARY)
  message(STATUS "bench/gl_compare: libOSMesa not found, Mesa comparison not built")
  return()
endif()
find_library(CANDELA_LIBM m)

file(GLOB CANDELA_GL_COMPARE_WORKLOADS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
set(CANDELA_GL_COMPARE_PROGRAMS)
foreach(source ${CANDELA_GL_COMPARE_WORKLOADS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name}_mesa ${source})
  target_link_libraries(${name}_mesa PRIVATE ${CANDELA_OSMESA_LIBRARY})
  add_executable(${name}_candela ${source})
  target_link_libraries(${name}_candela PRIVATE candela-gl)
  foreach(target ${name}_mesa ${name}_candela)
    set_target_properties(${target} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
    # candela_warnings carries C++-only flags; C gets its own equivalent set.
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wcast-align
      -Wimplicit-fallthrough $<$<BOOL:${CANDELA_WERROR}>:-Werror>)
    target_link_libraries(${target} PRIVATE candela_sanitize)
    if(CANDELA_LIBM)
      target_link_libraries(${target} PRIVATE ${CANDELA_LIBM})
    endif()
  endforeach()
  list(APPEND CANDELA_GL_COMPARE_PROGRAMS ${name}_mesa ${name}_candela)
endforeach()

add_executable(gl_compare_driver gl_compare_driver.cpp)
target_link_libraries(gl_compare_driver PRIVATE benchmark::benchmark candela_build_flags)
target_compile_definitions(gl_compare_driver PRIVATE
  CANDELA_GL_COMPARE_BIN_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(gl_compare_driver ${CANDELA_GL_COMPARE_PROGRAMS})
