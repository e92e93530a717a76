# The candela command line: main.cpp and the commands here, the built-in demo
# in demo/, the explain pages and their drawing canvas in explain/, the
# scene renderers in render/. Everything but main.cpp is a static library,
# so tests/apps can call the renderers in process as well as run the binary.
file(GLOB_RECURSE CANDELA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CANDELA_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(candela_app STATIC ${CANDELA_APP_SOURCES})
target_include_directories(candela_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(OpenEXR CONFIG REQUIRED)  # Debian libopenexr-dev: .exr output
target_link_libraries(candela_app PUBLIC candela candela-scene candela-raytrace CLI11::CLI11
                      PRIVATE OpenEXR::OpenEXR candela_build_flags)

add_executable(candela_cli main.cpp)
set_target_properties(candela_cli PROPERTIES OUTPUT_NAME candela)
target_link_libraries(candela_cli PRIVATE candela_app candela_build_flags)
target_compile_definitions(candela_cli PRIVATE CANDELA_VERSION_STRING="${PROJECT_VERSION}")
install(TARGETS candela_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
