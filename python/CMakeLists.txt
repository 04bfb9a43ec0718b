# The Python package vsing: the compiled module vsing._vsing (pybind11) and the pure-Python layer, assembled
# in <build>/python/vsing so that PYTHONPATH=<build>/python imports it, and installed into the site directory
# of the interpreter CMake found (Debian layout: lib/python3/dist-packages under /usr).
pybind11_add_module(vsing_python MODULE NO_EXTRAS
  src/module.cpp src/common.cpp src/core.cpp src/scenario.cpp src/map.cpp src/reconstruct.cpp src/singular_set.cpp src/servo.cpp
  src/validate.cpp src/temporal.cpp)
target_link_libraries(vsing_python PRIVATE vsing::core vsing::io vsing::map vsing::reconstruct vsing::servo
  vsing::validate vsing::temporal TBB::tbb vsing_warnings)
set(VSING_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/vsing)
set_target_properties(vsing_python PROPERTIES OUTPUT_NAME _vsing LIBRARY_OUTPUT_DIRECTORY ${VSING_PYTHON_PACKAGE_DIR})

# The pure-Python files, copied next to the module at build time (edits show up on the next build).
set(VSING_PYTHON_FILES __init__.py _errors.py _results.py __init__.pyi _vsing.pyi py.typed)
set(copied)
foreach(f ${VSING_PYTHON_FILES})
  add_custom_command(OUTPUT ${VSING_PYTHON_PACKAGE_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/vsing/${f} ${VSING_PYTHON_PACKAGE_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vsing/${f})
  list(APPEND copied ${VSING_PYTHON_PACKAGE_DIR}/${f})
endforeach()
add_custom_target(vsing_python_files ALL DEPENDS ${copied})
add_dependencies(vsing_python vsing_python_files)

if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_site "lib/python3/dist-packages")
else()
  set(default_site "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
endif()
# Recomputed when the prefix changes, unless given (-DVSING_PYTHON_INSTALL_DIR=..., relative: under the prefix).
if(NOT VSING_PYTHON_INSTALL_DIR)
  set(VSING_PYTHON_INSTALL_DIR ${default_site})
endif()
install(TARGETS vsing_python LIBRARY DESTINATION ${VSING_PYTHON_INSTALL_DIR}/vsing)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/vsing/ DESTINATION ${VSING_PYTHON_INSTALL_DIR}/vsing
  FILES_MATCHING PATTERN "*.py" PATTERN "*.pyi" PATTERN "py.typed" PATTERN "__pycache__" EXCLUDE)

if(VSING_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/python ${PROJECT_BINARY_DIR}/tests/python)
endif()
