# tests/apps: black-box tests of the candela command line (cli_test.cpp: a
# gtest binary that runs the built executable, whose path comes in as a
# compile definition, and checks exit codes, messages and the images it
# writes) and in-process tests of the scene renderers (*_test.cpp, linked
# with the command line's library).
file(GLOB apps_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(apps_tests ${apps_test_sources})
find_package(OpenEXR CONFIG REQUIRED)  # reads the .exr outputs back
target_link_libraries(apps_tests PRIVATE candela_app OpenEXR::OpenEXR GTest::gtest_main
                      candela_build_flags)
target_compile_definitions(apps_tests PRIVATE CANDELA_CLI_PATH="$<TARGET_FILE:candela_cli>"
  CANDELA_EXAMPLE_SCENES="${PROJECT_SOURCE_DIR}/examples/scenes"
  CANDELA_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
add_dependencies(apps_tests candela_cli)
candela_precompile_test_headers(apps_tests)
set_target_properties(apps_tests PROPERTIES CANDELA_TEST_CODE ON)  # -Og under the sanitizers
gtest_discover_tests(apps_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# README.md's command examples, run against this build (readme_examples.sh):
# the README cannot drift from the program. The GLUT example installs the
# build into a scratch prefix and builds with pkg-config, so it needs every
# installed target built; not in the sanitizer build, where a plain cc
# program cannot load the instrumented libraries.
if(CANDELA_SANITIZE)
  set(readme_glut off)
else()
  set(readme_glut on)
endif()
add_test(NAME apps.readme_examples
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/readme_examples.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR} ${readme_glut})
set_tests_properties(apps.readme_examples PROPERTIES TIMEOUT 300)
