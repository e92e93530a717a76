# The candela command line: main.cpp and the commands here, the built-in demo
# in demo/, the explain pages and their drawing canvas in explain/, the
# scene renderers in render/. Everything but main.cpp is a static library,
# so tests/apps can call the renderers in process as well as run the binary.
file(GLOB_RECURSE CANDELA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CANDELA_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(candela_app STATIC ${CANDELA_APP_SOURCES})
# CLI11 2.1 (Debian's) is header only with every function inline, so each
# file that includes it compiles the whole library again: 8-11 s in
# Release and 15-30 s under the sanitizers, for each of about 15 files. The
# files that declare options (they include CLI11 directly or through
# commands.hpp, explain/registry.hpp, explain/clip_view.hpp, option_checks.hpp)
# therefore compile as one translation unit, a CMake unity group: CLI11 once
# per build. The other sources compile one by one as usual.
set(cli_sources)
foreach(source ${CANDELA_APP_SOURCES})
  file(READ ${source} text)
  if(text MATCHES "#include (<CLI/CLI.hpp>|\"commands.hpp\"|\"explain/registry.hpp\"|\"explain/clip_view.hpp\"|\"option_checks.hpp\")")
    list(APPEND cli_sources ${source})
  endif()
endforeach()
set_target_properties(candela_app PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(${cli_sources} PROPERTIES UNITY_GROUP cli_options)
target_include_directories(candela_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(OpenEXR CONFIG REQUIRED)  # Debian libopenexr-dev: .exr output
target_link_libraries(candela_app PUBLIC candela candela-scene candela-raytrace candela-radiosity CLI11::CLI11
                      PRIVATE OpenEXR::OpenEXR candela_build_flags)

add_executable(candela_cli main.cpp)
set_target_properties(candela_cli PROPERTIES OUTPUT_NAME candela)
target_link_libraries(candela_cli PRIVATE candela_app candela_build_flags)
target_compile_definitions(candela_cli PRIVATE CANDELA_VERSION_STRING="${PROJECT_VERSION}")
install(TARGETS candela_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
