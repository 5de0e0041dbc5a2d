# The installed-library test (label "install"): install the project into a temporary prefix
# under this build tree, build examples/state_and_transport.c out of tree against it with
# pkg-config and with find_package(sonine), and check that they print what the in-tree build
# of the same example prints, and that the installed sonine-converge runs from the prefix.
add_executable(example_state_and_transport ${PROJECT_SOURCE_DIR}/examples/state_and_transport.c)
target_link_libraries(example_state_and_transport PRIVATE sonine)

find_program(SONINE_BASH bash)
if(NOT SONINE_BASH OR NOT TARGET sonine-converge)
  message(STATUS "tests/install: bash or sonine-converge missing, install test skipped")
  return()
endif()

add_test(NAME install_out_of_tree
         COMMAND ${SONINE_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.sh
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install-test
                 $<TARGET_FILE:example_state_and_transport> $<TARGET_FILE:sonine-converge>
                 ${CMAKE_C_COMPILER} ${CMAKE_COMMAND} ${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 "$<IF:$<BOOL:${CMAKE_BUILD_TYPE}>,${CMAKE_BUILD_TYPE},Release>")
# The nested build uses two jobs; tell ctest so that -j2 does not oversubscribe.
set_tests_properties(install_out_of_tree PROPERTIES LABELS "install" TIMEOUT 300 PROCESSORS 2)
