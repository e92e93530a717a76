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
# raytrace_bench: Candela's BVH against Embree (libembree-dev, benchmark
# only: found or skipped) and the path tracer against POV-Ray, so it links
# the ray tracer, the scene reader and the command line's renderers.
if(TARGET raytrace_bench)
  target_sources(raytrace_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/raytrace_bench_povray.cpp)
  target_link_libraries(raytrace_bench PRIVATE candela-raytrace candela_app)
  find_package(embree 3 CONFIG QUIET)
  if(embree_FOUND)
    target_link_libraries(raytrace_bench PRIVATE embree)
    target_compile_definitions(raytrace_bench PRIVATE CANDELA_HAVE_EMBREE)
  else()
    message(STATUS "raytrace_bench: Embree not found (scripts/install-deps.sh bench); Candela only")
  endif()
endif()
# radiosity_bench: the radiosity solver on the Cornell box, hemicube and
# ray-cast form factors side by side; the scene through the command line's
# scene conversion.
if(TARGET radiosity_bench)
  target_link_libraries(radiosity_bench PRIVATE candela-radiosity candela_app)
  target_compile_definitions(radiosity_bench PRIVATE
    CANDELA_EXAMPLE_SCENES="${PROJECT_SOURCE_DIR}/examples/scenes")
endif()
