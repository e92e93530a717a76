# One conformance case: runs the Mesa build and the Candela build of a
# program with the same arguments, then compare_images on their outputs.
# Invoked by CTest as `cmake -D... -P run_case.cmake` (see CMakeLists.txt);
# the test's environment carries GALLIUM_DRIVER=llvmpipe and LP_NUM_THREADS=1.
foreach(var MESA_EXE CANDELA_EXE COMPARE_EXE OUT_DIR CASE SIZE VARIANT CLASS EXT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_case.cmake: ${var} is not set")
  endif()
endforeach()

file(MAKE_DIRECTORY ${OUT_DIR} ${OUT_DIR}/failures)
# No Mesa side (the sanitizer build, CMakeLists.txt): the Candela program
# must run cleanly and write its output; nothing is compared.
if(MESA_EXE STREQUAL "")
  set(candela_out ${OUT_DIR}/${CASE}.candela.${EXT})
  file(REMOVE ${candela_out})
  execute_process(COMMAND ${CANDELA_EXE} ${candela_out} ${SIZE} ${VARIANT}
                  RESULT_VARIABLE candela_rc TIMEOUT 60)
  if(NOT candela_rc EQUAL 0 OR NOT EXISTS ${candela_out})
    message(FATAL_ERROR "FAIL: the Candela build exited with '${candela_rc}' or wrote nothing: "
                        "${CANDELA_EXE} ${candela_out} ${SIZE} ${VARIANT}")
  endif()
  return()
endif()
set(mesa_out ${OUT_DIR}/${CASE}.mesa.${EXT})
set(candela_out ${OUT_DIR}/${CASE}.candela.${EXT})
set(failure_png ${OUT_DIR}/failures/${CASE}.png)
file(REMOVE ${mesa_out} ${candela_out} ${failure_png})

execute_process(COMMAND ${MESA_EXE} ${mesa_out} ${SIZE} ${VARIANT}
                RESULT_VARIABLE mesa_rc TIMEOUT 30)
if(NOT mesa_rc EQUAL 0)
  message(FATAL_ERROR "the Mesa build failed (${mesa_rc}): ${MESA_EXE} ${mesa_out} ${SIZE} ${VARIANT}")
endif()

execute_process(COMMAND ${CANDELA_EXE} ${candela_out} ${SIZE} ${VARIANT}
                RESULT_VARIABLE candela_rc TIMEOUT 30)
if(NOT candela_rc EQUAL 0)
  message(FATAL_ERROR "FAIL: the Candela build exited with '${candela_rc}': "
                      "${CANDELA_EXE} ${candela_out} ${SIZE} ${VARIANT}\n"
                      "Mesa's output: ${mesa_out}")
endif()

execute_process(COMMAND ${COMPARE_EXE} ${CLASS} ${mesa_out} ${candela_out} ${failure_png}
                RESULT_VARIABLE compare_rc)
if(NOT compare_rc EQUAL 0)
  message(FATAL_ERROR "FAIL: ${CASE} (Mesa: ${mesa_out}, Candela: ${candela_out})")
endif()
