# Fails when a library header under SRC_DIR (src/vsing) outside config/ includes yaml-cpp, or one outside io/
# includes nlohmann/json: the areas return typed results and take typed options; JSON is written at the edge
# by <area>/<concept>_json.h writers, which may include <nlohmann/json_fwd.hpp> and nothing more of nlohmann (docs/design.md, "Results
# and options"). ALLOW (a ;-list of paths relative to SRC_DIR) names headers that are not checked yet.
# Usage: cmake -DSRC_DIR=<dir> [-DALLOW=a.h;b.h] -P check_headers.cmake
cmake_minimum_required(VERSION 3.20)
get_filename_component(SRC_DIR "${SRC_DIR}" ABSOLUTE)
if(NOT IS_DIRECTORY "${SRC_DIR}")
  message(FATAL_ERROR "SRC_DIR '${SRC_DIR}' is not a directory")
endif()
file(GLOB_RECURSE headers RELATIVE "${SRC_DIR}" "${SRC_DIR}/*.h" "${SRC_DIR}/*.hpp")
list(SORT headers)
set(bad "")
set(checked 0)
foreach(h IN LISTS headers)
  if(h IN_LIST ALLOW)
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  file(STRINGS "${SRC_DIR}/${h}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](nlohmann|yaml-cpp)/")
  foreach(l IN LISTS lines)
    if(h MATCHES "^config/" AND l MATCHES "[<\"]yaml-cpp/")
      continue()  # config/ reads the YAML
    endif()
    if(h MATCHES "^io/" AND l MATCHES "[<\"]nlohmann/")
      continue()  # io/ writes and reads the JSON manifests
    endif()
    if(h MATCHES "_json\\.h$" AND l MATCHES "[<\"]nlohmann/json_fwd\\.hpp[>\"]")
      continue()
    endif()
    string(STRIP "${l}" l)
    list(APPEND bad "  ${h}: ${l}")
  endforeach()
endforeach()
if(checked EQUAL 0)
  message(FATAL_ERROR "no header checked under '${SRC_DIR}'")
endif()
if(bad)
  list(JOIN bad "\n" text)
  message(FATAL_ERROR "library headers that include yaml-cpp outside config/ or nlohmann/json outside io/ (write a typed "
                      "result and an <area>/<concept>_json.h writer, or take a forward-declared YamlSection, instead):\n${text}")
endif()
message(STATUS "${checked} headers checked: none outside config/ includes yaml-cpp, none outside io/ nlohmann/json")
