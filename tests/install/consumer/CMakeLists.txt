# A user's project: finds an installed sonine through its CMake package and builds the
# example against the shared (sonine::sonine) and the static (sonine::sonine_static) library.
cmake_minimum_required(VERSION 3.18)
project(sonine_consumer LANGUAGES C)

find_package(sonine 0.1 REQUIRED)
message(STATUS "sonine package: ${sonine_DIR}")

if(NOT EXAMPLE_SOURCE)
  message(FATAL_ERROR "set EXAMPLE_SOURCE to examples/state_and_transport.c")
endif()
add_executable(example_shared ${EXAMPLE_SOURCE})
target_link_libraries(example_shared PRIVATE sonine::sonine)
add_executable(example_static ${EXAMPLE_SOURCE})
target_link_libraries(example_static PRIVATE sonine::sonine_static)
