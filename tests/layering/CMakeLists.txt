# Layering: no library header outside config/ reaches yaml-cpp and none outside io/ nlohmann/json, directly or
# through other vsing headers (check_headers.cmake, with its short list of YamlSection holders), and the check
# itself fails on a fixture tree that breaks the rule.
add_test(NAME Layering.NoJsonOrYamlInLibraryHeaders
  COMMAND ${CMAKE_COMMAND} -DSRC_DIR=${PROJECT_SOURCE_DIR}/src/vsing
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_headers.cmake)
# The fixture: refused are area/leaks.h (nlohmann/json.hpp), area/result_json.h and io/yaml_reader.h (yaml-cpp),
# and, through other headers, area/options.h (yaml-cpp via config/reader.h), area/inner.h and area/outer.h
# (nlohmann/json.hpp via leaks.h, one and two headers down). Allowed: area/clean_json.h (the forward
# declaration), area/writer_json.h (it, through clean_json.h), area/clean_options.h (a forward-declared
# YamlSection), io/yaml_reader.h's nlohmann/json and config/reader.h's yaml-cpp.
add_test(NAME Layering.CheckRefusesAFixtureThatBreaksTheRule
  COMMAND ${CMAKE_COMMAND} -DSRC_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fixture -P ${CMAKE_CURRENT_SOURCE_DIR}/check_headers.cmake)
set_tests_properties(Layering.CheckRefusesAFixtureThatBreaksTheRule PROPERTIES
  PASS_REGULAR_EXPRESSION "area/inner.h: reaches <nlohmann/json.hpp> through vsing/area/leaks.h[\n ]+area/leaks.h: #include <nlohmann/json.hpp>[\n ]+area/options.h: reaches <yaml-cpp/yaml.h> through vsing/config/reader.h[\n ]+area/outer.h: reaches <nlohmann/json.hpp> through vsing/area/inner.h -> vsing/area/leaks.h[\n ]+area/result_json.h: #include <yaml-cpp/yaml.h>[\n ]+io/yaml_reader.h: #include <yaml-cpp/yaml.h>"
  FAIL_REGULAR_EXPRESSION "clean_json.h:;config/reader.h:;yaml_reader.h: #include <nlohmann;clean_options.h:;writer_json.h:")
