cmake_minimum_required(VERSION 3.25)
project(CandelaConsumer LANGUAGES C CXX)
find_package(Candela REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE Candela::candela)
# The GL and GLUT libraries through the same package: each runs from the
# build tree with the rpath CMake derives from the imported targets.
add_executable(osmesa_consumer osmesa_main.c)
target_link_libraries(osmesa_consumer PRIVATE Candela::candela-gl)
add_executable(glut_consumer glut_main.c)
target_link_libraries(glut_consumer PRIVATE Candela::candela-glut)
