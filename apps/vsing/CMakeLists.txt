# The vsing command line: one file per subcommand (cmd_*.cpp), each registering itself; thin over the libraries.
file(GLOB VSING_CMD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(vsing main.cpp command.cpp figures.cpp run_report.cpp ${VSING_CMD_SOURCES})
target_link_libraries(vsing PRIVATE vsing::runtime vsing::io vsing::config CLI11::CLI11 TBB::tbb vsing_warnings)
foreach(lib export map reconstruct servo validate temporal)
  if(TARGET vsing::${lib})
    target_link_libraries(vsing PRIVATE vsing::${lib})
    target_compile_definitions(vsing PRIVATE VSING_HAVE_${lib})
  endif()
endforeach()
target_compile_definitions(vsing PRIVATE VSING_VERSION="${PROJECT_VERSION}"
  VSING_ANALYSIS_DIR="${PROJECT_SOURCE_DIR}/analysis" VSING_PYTHON="${VSING_PYTHON}")
# Only analysis_dir() needs it (the installed analysis scripts, relative to bin/: VsingInstallLayout.cmake).
set_source_files_properties(figures.cpp PROPERTIES COMPILE_DEFINITIONS VSING_INSTALL_ANALYSIS_REL="${VSING_INSTALL_ANALYSIS_REL}")
install(TARGETS vsing)
