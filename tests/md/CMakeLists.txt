# Molecular dynamics (sonine.md, sonine-md) against the theory, DSMC and exact contact
# mechanics.  The driver builds the Python extension from this build tree into its own folder
# (${CMAKE_BINARY_DIR}/md-python-<test file>, so it never races the python_pytest build
# or another md test) and runs pytest on
# one file of this folder.  It skips (77) only when LAMMPS (lmp) or a Python module is missing.
find_program(SONINE_PYTHON3_MD NAMES python3)
if(NOT SONINE_PYTHON3_MD OR SONINE_SANITIZE)
  return()
endif()
add_test(NAME md_short
  COMMAND ${SONINE_PYTHON3_MD} ${CMAKE_CURRENT_SOURCE_DIR}/run_md_tests.py
          --source ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR} test_md_short.py)
set_tests_properties(md_short PROPERTIES LABELS "python;md" SKIP_RETURN_CODE 77 TIMEOUT 600)
add_test(NAME md_long
  COMMAND ${SONINE_PYTHON3_MD} ${CMAKE_CURRENT_SOURCE_DIR}/run_md_tests.py
          --source ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR} test_md_long.py)
set_tests_properties(md_long PROPERTIES LABELS "python;md;long" SKIP_RETURN_CODE 77 TIMEOUT 7200)
add_test(NAME md_study_data
  COMMAND ${SONINE_PYTHON3_MD} ${CMAKE_CURRENT_SOURCE_DIR}/run_md_tests.py
          --source ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR} test_md_study_data.py)
set_tests_properties(md_study_data PROPERTIES LABELS "python;md" SKIP_RETURN_CODE 77 TIMEOUT 600)
