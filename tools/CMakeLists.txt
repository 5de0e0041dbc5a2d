# Each tools/*.c is one program of the same name.  Programs named sonine-* are the user tools
# and are installed into bin/; benchmarks (sonine-bench*) and any other program are built
# but stay in the build tree, and link the internal static target (they may use lib/ headers).  tools/common/ holds code
# shared by the tools (option parsing, output formats).
file(GLOB SONINE_TOOL_COMMON CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.c)
add_library(sonine_tool_common STATIC ${SONINE_TOOL_COMMON})
target_include_directories(sonine_tool_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
# The shared code carries no library: each program links either libsonine.so or the internal
# static target after it.
target_include_directories(sonine_tool_common PUBLIC
  $<TARGET_PROPERTY:sonine,INTERFACE_INCLUDE_DIRECTORIES>)

file(GLOB SONINE_TOOLS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
foreach(src ${SONINE_TOOLS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  if(name MATCHES "^sonine-" AND NOT name MATCHES "^sonine-bench")
    target_link_libraries(${name} PRIVATE sonine_tool_common sonine m)
    install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  else()
    target_link_libraries(${name} PRIVATE sonine_tool_common sonine_internal m)
  endif()
endforeach()

# sonine-md: molecular dynamics with LAMMPS (Python, module sonine.md); installed beside the
# compiled tools, it needs the Python package and the lmp executable at run time.
install(PROGRAMS ${CMAKE_CURRENT_SOURCE_DIR}/sonine-md DESTINATION ${CMAKE_INSTALL_BINDIR})
