# libcandela: the C++ core (core/, raster/, geom/, shade/, pipeline/).
# Sources are globbed per folder so that a new file in a stage folder is
# picked up without touching this list.
file(GLOB CANDELA_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
file(GLOB CANDELA_RASTER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/raster/*.cpp)
file(GLOB CANDELA_PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/*.cpp)
file(GLOB CANDELA_GEOM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/geom/*.cpp)
file(GLOB CANDELA_SHADE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shade/*.cpp)

# Shared, so that an installed libcandela serves programs linked with
# `pkg-config --libs candela` without listing its private dependencies.
add_library(candela SHARED ${CANDELA_CORE_SOURCES} ${CANDELA_RASTER_SOURCES}
  ${CANDELA_PIPELINE_SOURCES} ${CANDELA_GEOM_SOURCES} ${CANDELA_SHADE_SOURCES})
add_library(Candela::candela ALIAS candela)
target_include_directories(candela PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/candela>)
# Users of the headers need C++20 too; the exported target says so.
target_compile_features(candela PUBLIC cxx_std_20)
target_link_libraries(candela PUBLIC Threads::Threads PRIVATE PNG::PNG candela_build_flags)
# Calls inside the library need not go through the PLT.
target_compile_options(candela PRIVATE -fno-semantic-interposition)
set_target_properties(candela PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# libcandela-gl: the OpenGL 1.x entry points, OSMesa and GLU. Only the
# gl*/OSMesa*/glu* functions are exported (the Khronos headers mark them
# visibility("default")); everything else stays hidden.
# The sources compile once into an object library: the shared library is
# made of it, and gl_tests links the same objects directly, so white-box
# tests reach the (hidden) gl:: internals.
file(GLOB CANDELA_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp)
add_library(candela-gl-objects OBJECT ${CANDELA_GL_SOURCES})
target_link_libraries(candela-gl-objects PUBLIC candela PRIVATE candela_build_flags)
# include/GL/osmesa_candela.h: Candela's OSMesa attributes, for programs too.
target_include_directories(candela-gl-objects PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_compile_options(candela-gl-objects PRIVATE -fno-semantic-interposition)
set_target_properties(candela-gl-objects PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# Nearly every entry-point file includes dispatch.hpp, which brings the
# whole context; parsing it was 1.5 of the 1.9 s of CPU each of the 50 files
# took. Parsed once per build instead.
target_precompile_headers(candela-gl-objects PRIVATE "gl/dispatch.hpp" <algorithm> <array> <cmath>)
add_library(candela-gl SHARED $<TARGET_OBJECTS:candela-gl-objects>)
add_library(Candela::candela-gl ALIAS candela-gl)
target_link_libraries(candela-gl PUBLIC candela PRIVATE candela_build_flags)
target_include_directories(candela-gl PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(candela-gl PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
# glGetString(GL_VERSION) names the release.
target_compile_definitions(candela-gl-objects PRIVATE CANDELA_VERSION_STRING="${PROJECT_VERSION}")

# libcandela-glut: the headless GLUT (DESIGN.md, "Headless GLUT"). It is
# written over the public OSMesa/GL API only, so tests also build it over
# Mesa's OSMesa as the reference GLUT; libcandela provides the PNG writer.
file(GLOB CANDELA_GLUT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glut/*.cpp)
# As with GL, one object library makes both the shared library and the
# white-box tests.
# GLUT's fonts (glut/glut_font.hpp) are generated at build time from the
# Debian packages of the fonts themselves: X11's bitmap fonts through
# FreeType, and the Hershey stroke font.
find_package(Freetype REQUIRED)
add_executable(generate_glut_fonts glut/font_generator/generate_glut_fonts.cpp)
target_link_libraries(generate_glut_fonts PRIVATE Freetype::Freetype candela_build_flags)
set(glut_font_arguments)
foreach(font
    "kBitmap9By15|-misc-fixed-medium-r-normal--15-140-75-75-C-90-iso8859-1|misc/9x15-ISO8859-1.pcf.gz|xfonts-base"
    "kBitmap8By13|-misc-fixed-medium-r-normal--13-120-75-75-C-80-iso8859-1|misc/8x13-ISO8859-1.pcf.gz|xfonts-base"
    "kBitmapTimesRoman10|-adobe-times-medium-r-normal--10-100-75-75-p-54-iso8859-1|75dpi/timR10-ISO8859-1.pcf.gz|xfonts-75dpi"
    "kBitmapTimesRoman24|-adobe-times-medium-r-normal--24-240-75-75-p-124-iso8859-1|75dpi/timR24-ISO8859-1.pcf.gz|xfonts-75dpi"
    "kBitmapHelvetica10|-adobe-helvetica-medium-r-normal--10-100-75-75-p-56-iso8859-1|75dpi/helvR10-ISO8859-1.pcf.gz|xfonts-75dpi"
    "kBitmapHelvetica12|-adobe-helvetica-medium-r-normal--12-120-75-75-p-67-iso8859-1|75dpi/helvR12-ISO8859-1.pcf.gz|xfonts-75dpi"
    "kBitmapHelvetica18|-adobe-helvetica-medium-r-normal--18-180-75-75-p-98-iso8859-1|75dpi/helvR18-ISO8859-1.pcf.gz|xfonts-75dpi")
  string(REPLACE "|" ";" fields "${font}")
  list(GET fields 0 variable)
  list(GET fields 1 name)
  list(GET fields 2 path)
  list(GET fields 3 package)
  set(file /usr/share/fonts/X11/${path})
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "GLUT font ${file} is missing: install ${package} (scripts/install-deps.sh)")
  endif()
  list(APPEND glut_font_arguments bitmap ${variable} ${name} ${file})
  list(APPEND glut_font_files ${file})
endforeach()
set(hershey_roman /usr/share/hershey-fonts/futural.jhf)
if(NOT EXISTS ${hershey_roman})
  message(FATAL_ERROR "${hershey_roman} is missing: install hershey-fonts-data (scripts/install-deps.sh)")
endif()
list(APPEND glut_font_arguments stroke kStrokeRoman Roman ${hershey_roman} proportional
                                stroke kStrokeMonoRoman "Monospace Roman" ${hershey_roman} mono)
set(CANDELA_GLUT_FONT_DATA ${CMAKE_CURRENT_BINARY_DIR}/glut_font_data.cpp
    CACHE INTERNAL "the generated GLUT font tables, also compiled into the tests' GLUT over Mesa")
add_custom_command(OUTPUT ${CANDELA_GLUT_FONT_DATA}
  COMMAND generate_glut_fonts ${CANDELA_GLUT_FONT_DATA} ${glut_font_arguments}
  DEPENDS generate_glut_fonts ${glut_font_files} ${hershey_roman}
  COMMENT "Generating GLUT's font tables" VERBATIM)
add_custom_target(candela-glut-font-data DEPENDS ${CANDELA_GLUT_FONT_DATA})

add_library(candela-glut-objects OBJECT ${CANDELA_GLUT_SOURCES} ${CANDELA_GLUT_FONT_DATA})
target_link_libraries(candela-glut-objects PUBLIC candela PRIVATE candela_build_flags)
target_include_directories(candela-glut-objects PRIVATE ${PROJECT_SOURCE_DIR}/include)
set_target_properties(candela-glut-objects PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
add_library(candela-glut SHARED $<TARGET_OBJECTS:candela-glut-objects>)
add_library(Candela::candela-glut ALIAS candela-glut)
target_link_libraries(candela-glut PUBLIC candela-gl PRIVATE candela candela_build_flags)
set_target_properties(candela-glut PROPERTIES VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})

# libcandela-scene: the scene description, its JSON reader and the mesh
# importers (src/scene/: OBJ by tinyobjloader, glTF by tinygltf). Static
# and not installed: the candela command line and the tests link it; it
# keeps the JSON, OBJ and glTF libraries out of libcandela's interface.
find_package(nlohmann_json 3.10 CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
# tinygltf: Debian's header only (src/scene/tinygltf_implementation.cpp
# compiles it); its shared library is not linked.
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
file(GLOB CANDELA_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp)
add_library(candela-scene STATIC ${CANDELA_SCENE_SOURCES})
target_link_libraries(candela-scene PUBLIC candela nlohmann_json::nlohmann_json
  PRIVATE tinyobjloader::tinyobjloader candela_build_flags)
target_include_directories(candela-scene PRIVATE ${TINYGLTF_INCLUDE_DIR})
# The same tinygltf configuration in every file that includes it (the
# header's classes depend on it): images are not decoded.
target_compile_definitions(candela-scene PRIVATE TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE
  TINYGLTF_NO_EXTERNAL_IMAGE)
# tinygltf's implementation is a third-party parser that reads a file once
# per render: optimising it buys nothing and cost most of the scene
# library's build (measured on one core: -O3 22 s, -O1 14 s; under
# AddressSanitizer + UBSan at -O1 -g1 79 s, -O0 without them 9 s). So it
# compiles at -O1, and the sanitizer build leaves it uninstrumented: our
# code that calls it and everything it returns are still checked.
set(tinygltf_options -O1)
if(CANDELA_SANITIZE)
  set(tinygltf_options -O0 -g0 -fno-sanitize=all)
endif()
set_source_files_properties(scene/tinygltf_implementation.cpp PROPERTIES
  COMPILE_OPTIONS "${tinygltf_options}")

# libcandela-raytrace: the ray tracer of src/gi/raytrace (DESIGN.md: BVH,
# cameras, samplers, the Whitted and path integrators), over core, geom and
# shade only. Static and not installed: the command line, the tests and the
# benchmarks link it.
file(GLOB CANDELA_RAYTRACE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gi/raytrace/*.cpp)
add_library(candela-raytrace STATIC ${CANDELA_RAYTRACE_SOURCES})
# The AVX2 traversal (its own functions carry the target attribute) must
# round the triangle test exactly as the SSE path: no fused multiply-adds
# the compiler would otherwise form once FMA is enabled.
set_source_files_properties(gi/raytrace/wide_bvh8_avx2.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off")
target_link_libraries(candela-raytrace PUBLIC candela PRIVATE candela_build_flags)

# libcandela-radiosity: the radiosity renderer of src/gi/radiosity (DESIGN.md:
# patches and elements, hemicube form factors through the pipeline, ray-cast
# form factors on the ray tracer's BVH, the solvers, the solution file).
# Static and not installed, as the ray tracer.
file(GLOB CANDELA_RADIOSITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gi/radiosity/*.cpp)
add_library(candela-radiosity STATIC ${CANDELA_RADIOSITY_SOURCES})
target_link_libraries(candela-radiosity PUBLIC candela candela-raytrace
  PRIVATE nlohmann_json::nlohmann_json candela_build_flags)
