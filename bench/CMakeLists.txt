file(GLOB CANDELA_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${CANDELA_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE candela benchmark::benchmark candela_build_flags)
endforeach()
# gl_*_bench: the GL front end, linked with the library's objects so that a
# benchmark can build a gl::Context without OSMesa.
foreach(source ${CANDELA_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  if(name MATCHES "^gl_" AND TARGET candela-gl-objects)
    target_link_libraries(${name} PRIVATE candela-gl-objects)
  endif()
endforeach()
# The same OSMesa programs against Mesa and Candela, side by side.
add_subdirectory(gl_compare)
