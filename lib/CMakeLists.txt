# Every .c under lib/ is part of libsonine; each subfolder is one module (core, state,
# transport, engine, dsmc, ...), so adding a file needs no edit here.
file(GLOB_RECURSE SONINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)

add_library(sonine_objects OBJECT ${SONINE_SOURCES})
# Only the functions marked SONINE_API in the public headers are exported from libsonine.so
# (tests/abi checks the list); everything else is hidden.
set_target_properties(sonine_objects PROPERTIES POSITION_INDEPENDENT_CODE ON
  C_VISIBILITY_PRESET hidden)
target_include_directories(sonine_objects PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sonine_objects PUBLIC PkgConfig::GSL PkgConfig::FFTW3)
if(OpenMP_C_FOUND)
  target_link_libraries(sonine_objects PUBLIC OpenMP::OpenMP_C)
endif()

foreach(kind SHARED STATIC)
  if(kind STREQUAL SHARED)
    set(tgt sonine)
  else()
    set(tgt sonine_static)
  endif()
  add_library(${tgt} ${kind} $<TARGET_OBJECTS:sonine_objects>)
  set_target_properties(${tgt} PROPERTIES OUTPUT_NAME sonine VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR})
  target_include_directories(${tgt} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${tgt} PUBLIC $<BUILD_INTERFACE:PkgConfig::GSL> $<BUILD_INTERFACE:PkgConfig::FFTW3>
    $<INSTALL_INTERFACE:sonine::deps> Threads::Threads m)
  if(OpenMP_C_FOUND)
    target_link_libraries(${tgt} PUBLIC OpenMP::OpenMP_C)
  endif()
endforeach()
add_library(sonine::sonine ALIAS sonine)
add_library(sonine::sonine_static ALIAS sonine_static)

install(TARGETS sonine sonine_static EXPORT sonineTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The internal target: the static library plus the lib/ tree on the include path, for tests
# and benchmarks that need internal headers (#include "dsmc/rng.h").  Never installed.
add_library(sonine_internal INTERFACE)
target_include_directories(sonine_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sonine_internal INTERFACE sonine_static)
