# Unit, golden and end-to-end tests (ctest + GoogleTest); one test file per concept, under its area.
include(GoogleTest)
# vsing_add_test(NAME SOURCES ... LIBS ...): one GoogleTest executable, its cases registered with ctest.
function(vsing_add_test name)
  cmake_parse_arguments(A "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_LIBS} vsing_test_support GTest::gtest_main vsing_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "VSING_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endfunction()

# The shared testers are headers; the build's paths are compiled into support/test_paths.cpp alone, so that no
# other test object depends on where the checkout lies.
add_library(vsing_test_support STATIC support/test_paths.cpp)
target_include_directories(vsing_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(vsing_test_support PRIVATE
  VSING_PATH_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  VSING_PATH_BINARY="$<TARGET_FILE:vsing>"
  VSING_PATH_PYTHON="${VSING_PYTHON}"
  VSING_PATH_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

foreach(area core runtime io singular config export apps package map reconstruct servo validate temporal docs layering layout fuzz faults report reference)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
if(VSING_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(notebooks)  # examples/notebooks/: stored without outputs, executed with nbclient
