# One GLUT conformance case: runs the Mesa and the Candela build of a GLUT
# program with the same CANDELA_GLUT_* environment, then compare_images on
# the last frames. Invoked by CTest (see CMakeLists.txt, "GLUT programs").
foreach(var MESA_EXE CANDELA_EXE COMPARE_EXE OUT_DIR CASE FRAMES CLASS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_glut_case.cmake: ${var} is not set")
  endif()
endforeach()

file(MAKE_DIRECTORY ${OUT_DIR} ${OUT_DIR}/failures)
set(failure_png ${OUT_DIR}/failures/${CASE}.png)
foreach(side mesa candela)
  set(${side}_out ${OUT_DIR}/${CASE}.${side}.png)
  file(REMOVE ${${side}_out})
endforeach()
file(REMOVE ${failure_png})

function(run_side side exe output)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env CANDELA_GLUT_FRAMES=${FRAMES}
                          "CANDELA_GLUT_KEYS=${KEYS}" CANDELA_GLUT_OUTPUT=${output} ${exe}
                  WORKING_DIRECTORY ${OUT_DIR} RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 30)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "FAIL: the ${side} build exited with '${rc}': ${exe}\n${err}")
  endif()
endfunction()
# No Mesa side (the sanitizer build, CMakeLists.txt): the Candela program
# must run cleanly and write its frame; nothing is compared.
if(MESA_EXE STREQUAL "")
  run_side(Candela ${CANDELA_EXE} ${candela_out})
  if(NOT EXISTS ${candela_out})
    message(FATAL_ERROR "FAIL: the Candela build wrote no frame: ${CANDELA_EXE}")
  endif()
  return()
endif()
run_side(Mesa ${MESA_EXE} ${mesa_out})
run_side(Candela ${CANDELA_EXE} ${candela_out})

execute_process(COMMAND ${COMPARE_EXE} ${CLASS} ${mesa_out} ${candela_out} ${failure_png}
                RESULT_VARIABLE compare_rc)
if(NOT compare_rc EQUAL 0)
  message(FATAL_ERROR "FAIL: ${CASE} (Mesa: ${mesa_out}, Candela: ${candela_out})")
endif()
