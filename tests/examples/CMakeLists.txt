# Black-box tests of the example programs (examples/): each runs the built
# program as a user would and checks its exit status and the image it writes.
add_executable(examples_tests sphere_shading_test.cpp)
target_link_libraries(examples_tests PRIVATE candela GTest::gtest_main candela_build_flags)
target_compile_definitions(examples_tests PRIVATE
  SPHERE_SHADING_PATH="$<TARGET_FILE:sphere_shading>"
  EXAMPLES_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out")
add_dependencies(examples_tests sphere_shading)
gtest_discover_tests(examples_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# `make gallery`'s contact sheet (scripts/make-gallery.sh), browser check aside.
add_test(NAME examples.gallery_index
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_gallery.sh
                 ${PROJECT_BINARY_DIR}/examples/gallery_programs.tsv
                 ${CMAKE_CURRENT_BINARY_DIR}/gallery)
