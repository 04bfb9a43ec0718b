# The vsing command line: one file per subcommand (cmd_*.cpp), each registering itself; thin over the libraries.
file(GLOB VSING_CMD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(vsing main.cpp command.cpp figures.cpp run_report.cpp ${VSING_CMD_SOURCES})
target_link_libraries(vsing PRIVATE vsing::runtime vsing::io vsing::config CLI11::CLI11 TBB::tbb vsing_warnings)
foreach(lib export singular map reconstruct servo validate temporal)
  if(TARGET vsing::${lib})
    target_link_libraries(vsing PRIVATE vsing::${lib})
    target_compile_definitions(vsing PRIVATE VSING_HAVE_${lib})
  endif()
endforeach()
target_compile_definitions(vsing PRIVATE VSING_VERSION="${PROJECT_VERSION}")
# The command layer (options, JSON, orchestration; the computing is in the libraries, at the build type's
# level) is compiled at -O2 in Release: CLI11 (header-only in Debian 12) emits its parser and formatter in
# every command's object, and -O3 spends 15 to 40 % more compile time on them for no run time a user sees
# (docs/performance.md). Empty: the build type's level, as for the libraries.
set(VSING_APPS_OPTIMIZATION "-O2" CACHE STRING "Optimisation flag of apps/vsing in Release builds (empty: CMAKE_CXX_FLAGS_RELEASE's)")
if(VSING_APPS_OPTIMIZATION AND CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(vsing PRIVATE ${VSING_APPS_OPTIMIZATION})
endif()
# Only figures.cpp needs the paths (the source tree's analysis scripts, the interpreter, and the installed scripts
# relative to bin/: VsingInstallLayout.cmake); on that file alone, no other object depends on the checkout's place.
set_property(SOURCE figures.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  VSING_INSTALL_ANALYSIS_REL="${VSING_INSTALL_ANALYSIS_REL}"
  VSING_ANALYSIS_DIR="${PROJECT_SOURCE_DIR}/analysis"
  VSING_PYTHON="${VSING_PYTHON}")
install(TARGETS vsing COMPONENT vsing)  # the Debian package vsing (cmake/VsingPackage.cmake)
