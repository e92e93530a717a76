# Compiler flags live on INTERFACE targets (as pbrt does) so each library and
# executable opts in by linking them, and nothing leaks into consumers.

# Link with gold where the toolchain has it (binutils ships it with GCC on
# Debian): the default BFD linker takes 0.53 s to link a conformance program
# against Mesa's large libOSMesa, gold 0.06 s, and CI links some 270 such
# programs plus every test binary (measured on fog_mesa, 2026-12-13).
include(CheckLinkerFlag)
check_linker_flag(C "-fuse-ld=gold" CANDELA_HAVE_GOLD)
if(CANDELA_HAVE_GOLD)
  add_link_options(-fuse-ld=gold)
endif()

add_library(candela_warnings INTERFACE)
target_compile_options(candela_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
  -Wunused -Woverloaded-virtual -Wimplicit-fallthrough
  $<$<BOOL:${CANDELA_WERROR}>:-Werror>)

add_library(candela_sanitize INTERFACE)
if(CANDELA_SANITIZE)
  # -O1 -g1, after (and so instead of) the build type's -O2 -g: the
  # optimisation level ASan recommends, with line tables for its reports.
  # Compiling the whole suite at -O2 -g under both sanitizers took most of
  # CI's time; -O1 -g1 compiles in about 60 % of it (measured on
  # pipeline.cpp and render_lighting_test.cpp: 10.9 → 6.9 s, 12.9 → 7.0 s).
  # Test code (targets with the CANDELA_TEST_CODE property: the gtest
  # binaries) at -Og: its time goes in the library it calls, which stays at
  # -O1, and -Og compiles it in about 60 % of -O1's time (api_arrays_test.cpp
  # 10.4 → 7.0 s, triangle_test.cpp 13.6 → 7.0 s under both sanitizers; the
  # test objects of a clean build 604 → 441 s of CPU) while the suite runs
  # as fast (191 s against 197 s). -O0 compiles a little faster still but
  # its copies of inline functions slow the suite to 221 s.
  target_compile_options(candela_sanitize INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
    $<IF:$<BOOL:$<TARGET_PROPERTY:CANDELA_TEST_CODE>>,-Og,-O1> -g1)
  target_link_options(candela_sanitize INTERFACE -fsanitize=address,undefined)
endif()

# Everything Candela builds links this one target.
add_library(candela_build_flags INTERFACE)
target_link_libraries(candela_build_flags INTERFACE candela_warnings candela_sanitize)

# Optional packages (DESIGN.md, "Build and install"): each is used where it
# is found and skipped where it is not, and the build stays warning-free
# both ways. CANDELA_HIDE_OPTIONAL_PACKAGES builds as a machine without any
# of them would (.ci/run does once, so a warning or a missing #ifdef that
# only shows without a package cannot land unseen). Add every new optional
# find_package name here.
set(CANDELA_OPTIONAL_PACKAGES embree MPI)
option(CANDELA_HIDE_OPTIONAL_PACKAGES "Build as if no optional package were installed" OFF)
if(CANDELA_HIDE_OPTIONAL_PACKAGES)
  foreach(package ${CANDELA_OPTIONAL_PACKAGES})
    set(CMAKE_DISABLE_FIND_PACKAGE_${package} ON)
  endforeach()
endif()
