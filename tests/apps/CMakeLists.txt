# Black-box tests of the candela command line: a gtest binary that runs the
# built executable (its path comes in as a compile definition) and checks exit
# codes, messages and the PNGs it writes.
add_executable(apps_tests cli_test.cpp)
target_link_libraries(apps_tests PRIVATE candela GTest::gtest_main candela_build_flags)
target_compile_definitions(apps_tests PRIVATE CANDELA_CLI_PATH="$<TARGET_FILE:candela_cli>")
add_dependencies(apps_tests candela_cli)
gtest_discover_tests(apps_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
