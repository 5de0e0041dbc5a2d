# The Python package's pytest suite as one ctest test (label "python").  The driver builds the
# extension from the current build tree into ${CMAKE_BINARY_DIR}/python (so the test always
# exercises this build, whatever sonine a user has installed), then runs pytest on
# pycffi/tests.  Registered whenever a python3 interpreter exists; the driver reports the test
# as skipped (return code 77) only when cffi, numpy, pytest or hypothesis are not installed,
# and fails on anything else: a build error, an import error, a failing or missing test.
# Not registered in sanitizer builds: an ASan-instrumented static library cannot be loaded
# into an uninstrumented interpreter.
find_program(SONINE_PYTHON3 NAMES python3 DOC "Python interpreter for the Python package's tests")
if(NOT SONINE_PYTHON3)
  message(STATUS "python3 not found: the Python package's tests are not registered")
  return()
endif()
if(SONINE_SANITIZE)
  message(STATUS "sanitizer build: the Python package's tests are not registered")
  return()
endif()

add_test(NAME python_pytest
  COMMAND ${SONINE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py
          --source ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR})
set_tests_properties(python_pytest PROPERTIES LABELS "python" SKIP_RETURN_CODE 77 TIMEOUT 600)

# The packaging test (labels "python;packaging"): sdist and wheel by `python -m build`, each
# installed into a fresh venv with its tests run there, and the pkg-config build against an
# installed libsonine (tests/python/run_packaging.py).  It compiles libsonine twice, hence
# two processors and a long timeout.
add_test(NAME python_packaging
  COMMAND ${SONINE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/run_packaging.py
          --source ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR} --cmake ${CMAKE_COMMAND})
set_tests_properties(python_packaging PROPERTIES LABELS "python;packaging"
  SKIP_RETURN_CODE 77 TIMEOUT 900 PROCESSORS 2)
