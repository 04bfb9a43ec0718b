# Layering: no library header outside io/ includes nlohmann/json or yaml-cpp (check_headers.cmake), and the
# check itself fails on a fixture tree that breaks the rule.
add_test(NAME Layering.NoJsonOrYamlInLibraryHeaders
  COMMAND ${CMAKE_COMMAND} -DSRC_DIR=${PROJECT_SOURCE_DIR}/src/vsing
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_headers.cmake)
# The fixture: area/leaks.h includes nlohmann/json.hpp and area/result_json.h yaml-cpp (both refused),
# area/clean_json.h the forward declaration and io/reader.h yaml-cpp (both allowed).
add_test(NAME Layering.CheckRefusesAFixtureThatBreaksTheRule
  COMMAND ${CMAKE_COMMAND} -DSRC_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fixture -P ${CMAKE_CURRENT_SOURCE_DIR}/check_headers.cmake)
set_tests_properties(Layering.CheckRefusesAFixtureThatBreaksTheRule PROPERTIES
  PASS_REGULAR_EXPRESSION "area/leaks.h: #include <nlohmann/json.hpp>[\n ]+area/result_json.h: #include <yaml-cpp/yaml.h>"
  FAIL_REGULAR_EXPRESSION "clean_json.h:;io/reader.h:")
