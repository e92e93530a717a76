# The example programs: plain C programs written against GL/osmesa.h and
# GL/gl.h that link libcandela-gl exactly as a user's program would (the
# shared library and the system's Khronos headers, nothing internal). Each
# writes one PNG of the gallery (docs/gallery.md; `make gallery`).

add_library(candela_example_warnings INTERFACE)
target_compile_options(candela_example_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  $<$<BOOL:${CANDELA_WERROR}>:-Werror>)

# The programs of the gallery, in the order `make gallery` runs them.
set(CANDELA_GALLERY_EXAMPLES sphere_shading)

foreach(example ${CANDELA_GALLERY_EXAMPLES})
  add_executable(${example} ${example}.c)
  set_target_properties(${example} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
  target_link_libraries(${example} PRIVATE candela-gl PNG::PNG m candela_example_warnings
                        candela_sanitize)
endforeach()

add_custom_target(candela_examples DEPENDS ${CANDELA_GALLERY_EXAMPLES})
# The list `make gallery` reads: one program a line, each run as
# `PROGRAM OUTPUT.png`.
string(REPLACE ";" "\n" gallery_lines "${CANDELA_GALLERY_EXAMPLES}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/gallery_programs.txt "${gallery_lines}\n")
