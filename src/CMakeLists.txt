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
target_compile_options(candela-gl-objects PRIVATE -fno-semantic-interposition)
set_target_properties(candela-gl-objects PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
add_library(candela-gl SHARED $<TARGET_OBJECTS:candela-gl-objects>)
add_library(Candela::candela-gl ALIAS candela-gl)
target_link_libraries(candela-gl PUBLIC candela PRIVATE candela_build_flags)
set_target_properties(candela-gl PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
# glGetString(GL_VERSION) names the release.
target_compile_definitions(candela-gl-objects PRIVATE CANDELA_VERSION_STRING="${PROJECT_VERSION}")

# libcandela-glut: the headless GLUT (DESIGN.md, "Headless GLUT"). It is
# written over the public OSMesa/GL API only, so tests also build it over
# Mesa's OSMesa as the reference GLUT; libcandela provides the PNG writer.
file(GLOB CANDELA_GLUT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glut/*.cpp)
# As with GL, one object library makes both the shared library and the
# white-box tests.
add_library(candela-glut-objects OBJECT ${CANDELA_GLUT_SOURCES})
target_link_libraries(candela-glut-objects PUBLIC candela PRIVATE candela_build_flags)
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
