# Compiler flags live on INTERFACE targets (as pbrt does) so each library and
# executable opts in by linking them, and nothing leaks into consumers.

add_library(candela_warnings INTERFACE)
target_compile_options(candela_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
  -Wunused -Woverloaded-virtual -Wimplicit-fallthrough
  $<$<BOOL:${CANDELA_WERROR}>:-Werror>)

add_library(candela_sanitize INTERFACE)
if(CANDELA_SANITIZE)
  target_compile_options(candela_sanitize INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(candela_sanitize INTERFACE -fsanitize=address,undefined)
endif()

# Everything Candela builds links this one target.
add_library(candela_build_flags INTERFACE)
target_link_libraries(candela_build_flags INTERFACE candela_warnings candela_sanitize)
