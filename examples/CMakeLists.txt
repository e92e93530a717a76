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

# The GLUT programs of examples/glut/ (textbook GLUT programs, each also
# compared with Mesa by tests/conformance), linked with libcandela-glut as a
# user's program would be. The gallery runs each with the frames and keys
# of its last `// glut-case:` line (the state the program was driven to).
file(GLOB glut_example_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glut/*.c)
set(gallery_lines "")
foreach(example ${CANDELA_GALLERY_EXAMPLES})
  string(APPEND gallery_lines
    "osmesa\t${example}\t$<TARGET_FILE:${example}>\texamples/${example}.c\t1\t-\n")
endforeach()
set(glut_example_targets)
foreach(source ${glut_example_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(example_glut_${name} ${source})
  set_target_properties(example_glut_${name} PROPERTIES OUTPUT_NAME ${name}
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/glut C_STANDARD 11)
  target_link_libraries(example_glut_${name} PRIVATE candela-glut m candela_example_warnings
                        candela_sanitize)
  list(APPEND glut_example_targets example_glut_${name})
  file(STRINGS ${source} case_lines REGEX "^// glut-case: ")
  list(GET case_lines -1 last_case)
  string(REGEX REPLACE "^// glut-case: *[^ ]+ +([0-9]+) *([^ ]*).*" "\\1;\\2" case "${last_case}")
  list(GET case 0 frames)
  list(GET case 1 keys)
  if(keys STREQUAL "")
    set(keys "-")
  endif()
  string(APPEND gallery_lines
    "glut\t${name}\t$<TARGET_FILE:example_glut_${name}>\texamples/glut/${name}.c\t${frames}\t${keys}\n")
endforeach()

# The example scenes through the command line (`candela render SCENE`),
# the built-in default scene, and the display stage: one scene shown on an
# RGB332 display without dithering (banding), with ordered dithering and
# with Floyd–Steinberg error diffusion.
foreach(scene cornell-box spheres materials torus pyramid)
  string(APPEND gallery_lines "scene\tscene_${scene}\t$<TARGET_FILE:candela_cli>\t"
                              "examples/scenes/${scene}.json\t-\t-\n")
endforeach()
string(APPEND gallery_lines
  "scene\tdefault_scene\t$<TARGET_FILE:candela_cli>\tapps/candela/demo/default_scene.cpp\t-\t-\n")
foreach(dither none ordered floyd-steinberg)
  string(APPEND gallery_lines "scene\trgb332_dither_${dither}\t$<TARGET_FILE:candela_cli>\t"
                              "examples/scenes/spheres.json\t--display rgb332 --dither ${dither}\t-\n")
endforeach()

add_custom_target(candela_examples DEPENDS ${CANDELA_GALLERY_EXAMPLES} ${glut_example_targets}
                                           candela_cli)
# The list `make gallery` reads (scripts/make-gallery.sh): one program a
# line, tab-separated: kind (osmesa: run as `PROGRAM OUTPUT.png`; glut: run
# with CANDELA_GLUT_* set; scene: `candela render SOURCE ARGS -o OUTPUT.png`,
# a .cpp source being the built-in default scene), name, executable,
# source, frames (scene: the extra arguments), keys ("-": none).
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/gallery_programs.tsv CONTENT "${gallery_lines}")
