# Script tests of the command-line tool sonine-converge (label "tool"): each case of
# check_converge.py runs the built binary and checks its exit status and output.
if(NOT TARGET sonine_tool_common)
  return() # tools not built (SONINE_BUILD_TOOLS=OFF)
endif()
find_package(Python3 COMPONENTS Interpreter)

if(TARGET sonine-converge AND Python3_Interpreter_FOUND)
set(SONINE_TOOL_CASES usage_errors numeric_failure json_keys sweep_count alpha0_follows
    csv_json_agree elastic_identity equal_intruders c0_zero text_table help_version
    engine_closed_form engine_elastic engine_c0_zero orders_keys mc_estimator reference_corner
    reference_error_bar reference_enoconv refused_orders progress_line edge_reproducers fuzz
    csv_table_rows help_json_shape interrupt_sweep)
foreach(case ${SONINE_TOOL_CASES})
  add_test(NAME tool_converge_${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_converge.py
                   $<TARGET_FILE:sonine-converge> ${case})
  set_tests_properties(tool_converge_${case} PROPERTIES LABELS "tool" TIMEOUT 120)
endforeach()
# The fuzz test also runs in the sanitizer job of CI (label "sanitize"): its budget is
# bounded (40 s or 1500 runs), every run a sanitizer-instrumented tool.
set_tests_properties(tool_converge_fuzz PROPERTIES LABELS "tool;sanitize")
# docs/cli.md's option tables are sonine-converge --help-markdown (the library's parameter
# table and the tool's --help): the test fails, with a diff and the command that regenerates
# them, when the guide is out of date.
add_test(NAME tool_converge_cli_docs_current
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/sonine-cli-docs.py --check
                 --tool $<TARGET_FILE:sonine-converge> --doc ${PROJECT_SOURCE_DIR}/docs/cli.md)
set_tests_properties(tool_converge_cli_docs_current PROPERTIES LABELS "tool;docs" TIMEOUT 60)
else()
  message(STATUS "tests/tool: python3 missing, the sonine-converge script tests are skipped")
endif()

# The tools' outputs byte for byte against tests/data/golden (52 invocations of
# sonine-converge and sonine-dsmc, under a second; check_golden.py says how to regenerate
# the files after an intended change).
if(TARGET sonine-converge AND TARGET sonine-dsmc AND Python3_Interpreter_FOUND)
  add_test(NAME tool_outputs_are_byte_identical_to_the_golden_files
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_golden.py
                   $<TARGET_FILE_DIR:sonine-converge> ${PROJECT_SOURCE_DIR}/tests/data/golden)
  set_tests_properties(tool_outputs_are_byte_identical_to_the_golden_files PROPERTIES
                       LABELS "tool" TIMEOUT 120)
endif()

# The shared tool code (numbers, sweeps, table writer) as a Check program: a C unit test
# (label "c", which the sanitizer run covers) of the tools' code (label "tool").
add_executable(test_tool_common ${CMAKE_CURRENT_SOURCE_DIR}/test_tool_common.c)
target_link_libraries(test_tool_common PRIVATE sonine_tool_common sonine_test_support)
add_test(NAME test_tool_common COMMAND test_tool_common)
set_tests_properties(test_tool_common PROPERTIES LABELS "c;tool" ENVIRONMENT "CK_FORK=no")
