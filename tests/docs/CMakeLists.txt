# The C API reference builds without a Doxygen warning (label "docs"): every public function,
# type, field, enumerator and macro has its doc comment.  The full reference (with the Python
# part, which fetches pdoc) is the `docs` target, built by CI.
find_program(SONINE_DOXYGEN NAMES doxygen)
find_program(SONINE_DOCS_BASH NAMES bash)
if(NOT SONINE_DOXYGEN OR NOT SONINE_DOCS_BASH)
  message(STATUS "tests/docs: doxygen or bash missing, C reference test not registered")
  return()
endif()
add_test(NAME docs_c_reference
  COMMAND ${SONINE_DOCS_BASH} ${PROJECT_SOURCE_DIR}/docs/api/build.sh ${PROJECT_SOURCE_DIR}
          ${PROJECT_BINARY_DIR} --c-only)
set_tests_properties(docs_c_reference PROPERTIES LABELS "docs")
