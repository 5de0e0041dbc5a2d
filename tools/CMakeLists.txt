# Each tools/*.c is one program of the same name.  Programs named sonine-* are installed;
# the others (benchmarks, figure helpers) stay in the build tree.  tools/common/ holds code
# shared by the tools (option parsing, output formats).
file(GLOB SONINE_TOOL_COMMON CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.c)
add_library(sonine_tool_common STATIC ${SONINE_TOOL_COMMON})
target_include_directories(sonine_tool_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(sonine_tool_common PUBLIC sonine)

file(GLOB SONINE_TOOLS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
foreach(src ${SONINE_TOOLS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sonine_tool_common m)
  if(name MATCHES "^sonine-")
    install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()

# sonine-md: molecular dynamics with LAMMPS (Python, module sonine.md); installed beside the
# compiled tools, it needs the Python package and the lmp executable at run time.
install(PROGRAMS ${CMAKE_CURRENT_SOURCE_DIR}/sonine-md DESTINATION ${CMAKE_INSTALL_BINDIR})
