# The pytest suite of the Python package, one ctest per file, run by the interpreter the module was built for.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE vsing_no_pytest OUTPUT_QUIET ERROR_QUIET)
if(vsing_no_pytest)
  message(STATUS "vsing: pytest not found for ${Python3_EXECUTABLE}: the Python tests are not registered")
  return()
endif()
foreach(t evaluate scenario sweep servo validate_temporal runtime stubs examples install bad_arguments plots singular_set analysis_files p3p)
  add_test(NAME python_${t}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.py)
  set_tests_properties(python_${t} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;VSING_BINARY=$<TARGET_FILE:vsing>;VSING_DATA_DIR=${PROJECT_SOURCE_DIR}/data;CI=1;VSING_BUILD_DIR=${PROJECT_BINARY_DIR};VSING_CMAKE=${CMAKE_COMMAND}"
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
# Timing-sensitive (two threads against one): alone on the machine.
set_tests_properties(python_runtime PROPERTIES RUN_SERIAL TRUE)
# Installs the whole build (as Package.FindPackageConsumer does): the two must not write the build's
# install_manifest.txt at once.
set_tests_properties(python_install PROPERTIES RESOURCE_LOCK vsing_install)
# Issue 22's Python classes: allocation failures, memory refusals, Ctrl-C, out-of-range numbers. Each case
# runs a child interpreter or times a call against its own uninterrupted duration: alone on the machine.
add_test(NAME python_hostile
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_hostile.py)
set_tests_properties(python_hostile PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;VSING_BINARY=$<TARGET_FILE:vsing>;VSING_DATA_DIR=${PROJECT_SOURCE_DIR}/data;CI=1"
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} RUN_SERIAL TRUE)
