# The Python package vsing: the compiled module vsing._vsing (pybind11) and the pure-Python layer, assembled
# in <build>/python/vsing so that PYTHONPATH=<build>/python imports it, and installed into the site directory
# of the interpreter CMake found (Debian layout: lib/python3/dist-packages under /usr).
pybind11_add_module(vsing_python MODULE NO_EXTRAS
  src/module.cpp src/common.cpp src/core.cpp src/scenario.cpp src/map.cpp src/reconstruct.cpp src/singular_set.cpp src/servo.cpp
  src/validate.cpp src/temporal.cpp)
target_link_libraries(vsing_python PRIVATE vsing::core vsing::runtime vsing::io vsing::config vsing::map vsing::singular vsing::reconstruct vsing::servo
  vsing::validate vsing::temporal TBB::tbb vsing_warnings)
set(VSING_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/vsing)
set_target_properties(vsing_python PROPERTIES OUTPUT_NAME _vsing LIBRARY_OUTPUT_DIRECTORY ${VSING_PYTHON_PACKAGE_DIR})

# The pure-Python files, copied next to the module at build time (edits show up on the next build).
set(VSING_PYTHON_FILES __init__.py _errors.py _results.py plots.py __init__.pyi _vsing.pyi py.typed)
set(copied)
foreach(f ${VSING_PYTHON_FILES})
  add_custom_command(OUTPUT ${VSING_PYTHON_PACKAGE_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/vsing/${f} ${VSING_PYTHON_PACKAGE_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vsing/${f})
  list(APPEND copied ${VSING_PYTHON_PACKAGE_DIR}/${f})
endforeach()
add_custom_target(vsing_python_files ALL DEPENDS ${copied})
add_dependencies(vsing_python vsing_python_files)

# _layout.py: where this copy of the package finds analysis/ (vsing.plots) and data/ (vsing.data_dir): the
# source tree for the build tree's copy, <prefix>/share/vsing relative to the package for an installed one.
set(VSING_LAYOUT_ANALYSIS ${PROJECT_SOURCE_DIR}/analysis)
set(VSING_LAYOUT_DATA ${PROJECT_SOURCE_DIR}/data)
configure_file(vsing/_layout.py.in ${VSING_PYTHON_PACKAGE_DIR}/_layout.py @ONLY)

if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_site "lib/python3/dist-packages")
else()
  set(default_site "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
endif()
# Recomputed when the prefix changes, unless given (-DVSING_PYTHON_INSTALL_DIR=..., relative: under the prefix).
if(NOT VSING_PYTHON_INSTALL_DIR)
  set(VSING_PYTHON_INSTALL_DIR ${default_site})
endif()
# vsing_install_python_package(SITE COMPONENT [EXCLUDE_FROM_ALL]): the package into SITE/vsing.
function(vsing_install_python_package site component)
  vsing_relative_install_path(VSING_LAYOUT_ANALYSIS ${site}/vsing ${VSING_INSTALL_SHAREDIR}/analysis)
  vsing_relative_install_path(VSING_LAYOUT_DATA ${site}/vsing ${VSING_INSTALL_SHAREDIR}/data)
  set(layout ${CMAKE_CURRENT_BINARY_DIR}/layout-${component}/_layout.py)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/vsing/_layout.py.in ${layout} @ONLY)
  install(TARGETS vsing_python LIBRARY DESTINATION ${site}/vsing COMPONENT ${component} ${ARGN})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/vsing/ DESTINATION ${site}/vsing COMPONENT ${component} ${ARGN}
    FILES_MATCHING PATTERN "*.py" PATTERN "*.pyi" PATTERN "py.typed" PATTERN "__pycache__" EXCLUDE)
  install(FILES ${layout} DESTINATION ${site}/vsing COMPONENT ${component} ${ARGN})
endfunction()
# `cmake --install`: the site directory of the configured prefix. The Debian package (cmake/VsingPackage.cmake)
# installs under /usr whatever the build's prefix, so it takes the python_deb copy in Debian's
# lib/python3/dist-packages instead (a component of its own, left out of a plain install).
vsing_install_python_package(${VSING_PYTHON_INSTALL_DIR} python)
vsing_install_python_package(lib/python3/dist-packages python_deb EXCLUDE_FROM_ALL)

if(VSING_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/python ${PROJECT_BINARY_DIR}/tests/python)
endif()
