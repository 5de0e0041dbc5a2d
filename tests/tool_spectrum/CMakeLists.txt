# Script tests of the spectra of the tools (label "tool"): sonine-converge --omega (and
# sonine-dsmc --spectrum when that tool offers it); each case of check_spectrum.py runs the
# built binary and checks its exit status and output.
if(NOT TARGET sonine-converge)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "tests/tool_spectrum: python3 missing, the spectrum tool tests are skipped")
  return()
endif()
foreach(case converge_json converge_text converge_csv converge_usage omega_fuzz
             refused_frequency)
  add_test(NAME tool_spectrum_${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_spectrum.py
                   $<TARGET_FILE:sonine-converge> ${case})
  set_tests_properties(tool_spectrum_${case} PROPERTIES LABELS "tool" TIMEOUT 120)
endforeach()
# The seeded --omega fuzz also runs in the sanitizer build of CI (label "sanitize": the
# instrumented tool on values across the whole double range)
set_tests_properties(tool_spectrum_omega_fuzz PROPERTIES LABELS "tool;sanitize")
