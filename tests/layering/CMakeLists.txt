# Layering: no library header outside config/ includes yaml-cpp and none outside io/ nlohmann/json
# (check_headers.cmake), and the check itself fails on a fixture tree that breaks the rule.
add_test(NAME Layering.NoJsonOrYamlInLibraryHeaders
  COMMAND ${CMAKE_COMMAND} -DSRC_DIR=${PROJECT_SOURCE_DIR}/src/vsing
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_headers.cmake)
# The fixture: area/leaks.h includes nlohmann/json.hpp, area/result_json.h and io/yaml_reader.h yaml-cpp (all
# refused); area/clean_json.h the forward declaration, io/yaml_reader.h nlohmann/json and config/reader.h
# yaml-cpp (all allowed).
add_test(NAME Layering.CheckRefusesAFixtureThatBreaksTheRule
  COMMAND ${CMAKE_COMMAND} -DSRC_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fixture -P ${CMAKE_CURRENT_SOURCE_DIR}/check_headers.cmake)
set_tests_properties(Layering.CheckRefusesAFixtureThatBreaksTheRule PROPERTIES
  PASS_REGULAR_EXPRESSION "area/leaks.h: #include <nlohmann/json.hpp>[\n ]+area/result_json.h: #include <yaml-cpp/yaml.h>[\n ]+io/yaml_reader.h: #include <yaml-cpp/yaml.h>"
  FAIL_REGULAR_EXPRESSION "clean_json.h:;config/reader.h:;yaml_reader.h: #include <nlohmann")
