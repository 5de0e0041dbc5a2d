# Script tests of the closures and derived-quantity checks as the command line sees them
# (label "tool"): reproducers of derived cumulants out of range, message digits, closures
# that follow, α0 that follows α.
if(NOT TARGET sonine-converge)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  foreach(case derived_c0 message_digits equal_intruders_user_closures)
    add_test(NAME tool_closures_${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_closures.py
                     $<TARGET_FILE:sonine-converge> ${case})
    set_tests_properties(tool_closures_${case} PROPERTIES LABELS "tool" TIMEOUT 120)
  endforeach()
endif()
