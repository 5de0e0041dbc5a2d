# Script tests of the command-line tool sonine-converge (label "tool"): each case of
# check_converge.py runs the built binary and checks its exit status and output.
find_package(Python3 COMPONENTS Interpreter)
if(NOT TARGET sonine-converge OR NOT Python3_Interpreter_FOUND)
  message(STATUS "tests/tool: sonine-converge or python3 missing, tool tests skipped")
  return()
endif()

set(SONINE_TOOL_CASES usage_errors numeric_failure json_keys sweep_count alpha0_follows
    csv_json_agree elastic_identity text_table help_version)
foreach(case ${SONINE_TOOL_CASES})
  add_test(NAME tool_converge_${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_converge.py
                   $<TARGET_FILE:sonine-converge> ${case})
  set_tests_properties(tool_converge_${case} PROPERTIES LABELS "tool" TIMEOUT 120)
endforeach()
