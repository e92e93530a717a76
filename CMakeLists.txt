cmake_minimum_required(VERSION 3.25)
project(Candela VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "A software renderer for the classic graphics pipeline")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CANDELA_WERROR "Treat compiler warnings as errors" ON)
option(CANDELA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CANDELA_BUILD_TESTS "Build the unit tests" ON)
option(CANDELA_BUILD_BENCH "Build the benchmarks" ON)
option(CANDELA_BUILD_EXAMPLES "Build the example programs (examples/, the gallery)" ON)

include(GNUInstallDirs)
include(cmake/CandelaOptions.cmake)

find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_subdirectory(src)
add_subdirectory(apps/candela)
if(CANDELA_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(CANDELA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(CANDELA_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

include(cmake/CandelaInstall.cmake)
