# Fails when a library header under SRC_DIR (src/vsing) outside config/ includes yaml-cpp, or one outside io/
# includes nlohmann/json: the areas return typed results and take typed options; JSON is written at the edge
# by <area>/<concept>_json.h writers, which may include <nlohmann/json_fwd.hpp> and nothing more of nlohmann
# (docs/design.md, "Results and options").
# The rule holds through includes too: a header outside config/ must not reach yaml-cpp through any chain of
# vsing headers ("vsing/..." includes, followed transitively), and one outside io/ must not reach
# <nlohmann/json.hpp>, except the few headers of YAML_HOLDERS below, each with its reason. A parser takes
# `const YamlSection&` through a forward declaration (`class YamlSection;`), so its header needs neither.
# ALLOW (a ;-list of paths relative to SRC_DIR) names headers that are not checked yet.
# Usage: cmake -DSRC_DIR=<dir> [-DALLOW=a.h;b.h] -P check_headers.cmake
cmake_minimum_required(VERSION 3.20)
get_filename_component(SRC_DIR "${SRC_DIR}" ABSOLUTE)
if(NOT IS_DIRECTORY "${SRC_DIR}")
  message(FATAL_ERROR "SRC_DIR '${SRC_DIR}' is not a directory")
endif()

# Headers outside config/ that must reach yaml-cpp, because they hold a YamlSection by value. An entry that
# no longer reaches it is an error too, so that the list only ever shrinks.
set(YAML_HOLDERS
  validate/grid.h      # ControllerGrid::base and SearchSpec::base: the controller mapping a grid varies
  validate/campaign.h  # Campaign::grids holds those ControllerGrids
  validate/outputs.h   # Explorations holds the campaign's SearchSpecs
)

file(GLOB_RECURSE headers RELATIVE "${SRC_DIR}" "${SRC_DIR}/*.h" "${SRC_DIR}/*.hpp")
list(SORT headers)

# The includes of each header: vsing headers (relative to SRC_DIR) and yaml-cpp / nlohmann ones.
foreach(h IN LISTS headers)
  file(STRINGS "${SRC_DIR}/${h}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](nlohmann|yaml-cpp|vsing)/")
  set(inner_${h} "")
  set(outer_${h} "")
  foreach(l IN LISTS lines)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"].*$" "\\1" inc "${l}")
    if(inc MATCHES "^vsing/(.*)$")
      if(EXISTS "${SRC_DIR}/${CMAKE_MATCH_1}")
        list(APPEND inner_${h} "${CMAKE_MATCH_1}")
      endif()
    else()
      list(APPEND outer_${h} "${inc}")
    endif()
  endforeach()
endforeach()

# reach(h): sets reach_<h> to the yaml-cpp / nlohmann includes h reaches through other vsing headers, each as
# "<include>|<chain>" for the first chain found (breadth first, so the shortest).
function(reach h)
  set(seen "${h}")
  set(queue "${h}")
  set(chain_${h} "")
  set(found "")
  while(queue)
    list(POP_FRONT queue v)
    foreach(w IN LISTS inner_${v})
      if(w IN_LIST seen)
        continue()
      endif()
      list(APPEND seen "${w}")
      list(APPEND queue "${w}")
      if(chain_${v} STREQUAL "")
        set(chain_${w} "vsing/${w}")
      else()
        set(chain_${w} "${chain_${v}} -> vsing/${w}")
      endif()
      foreach(x IN LISTS outer_${w})
        list(APPEND found "${x}|${chain_${w}}")
      endforeach()
    endforeach()
  endwhile()
  set(reach_${h} "${found}" PARENT_SCOPE)
endfunction()

set(bad "")
set(checked 0)
foreach(h IN LISTS headers)
  if(h IN_LIST ALLOW)
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  # Direct includes.
  foreach(inc IN LISTS outer_${h})
    if(inc MATCHES "^vsing/")
      continue()
    endif()
    if(h MATCHES "^config/" AND inc MATCHES "^yaml-cpp/")
      continue()  # config/ reads the YAML
    endif()
    if(h MATCHES "^io/" AND inc MATCHES "^nlohmann/")
      continue()  # io/ writes and reads the JSON manifests
    endif()
    if(h STREQUAL "config/schema_json.h" AND inc STREQUAL "nlohmann/json.hpp")
      continue()  # the schemas' JSON visitor, for the *_json.cpp writers (no other header includes it)
    endif()
    if(h MATCHES "_json\\.h$" AND inc STREQUAL "nlohmann/json_fwd.hpp")
      continue()
    endif()
    list(APPEND bad "  ${h}: #include <${inc}>")
  endforeach()
  # Through other vsing headers.
  reach("${h}")
  set(reached_yaml FALSE)
  set(reported "")
  foreach(r IN LISTS reach_${h})
    string(REPLACE "|" ";" parts "${r}")
    list(GET parts 0 inc)
    list(GET parts 1 chain)
    if(inc MATCHES "^yaml-cpp/")
      set(reached_yaml TRUE)
      if(h MATCHES "^config/" OR h IN_LIST YAML_HOLDERS)
        continue()
      endif()
    elseif(inc MATCHES "^nlohmann/")
      if(h MATCHES "^io/" OR inc STREQUAL "nlohmann/json_fwd.hpp")
        continue()
      endif()
    endif()
    if(inc IN_LIST reported)
      continue()
    endif()
    list(APPEND reported "${inc}")
    list(APPEND bad "  ${h}: reaches <${inc}> through ${chain}")
  endforeach()
  if(h IN_LIST YAML_HOLDERS AND NOT reached_yaml)
    list(APPEND bad "  ${h}: listed in YAML_HOLDERS but reaches no yaml-cpp header: delete it from the list in check_headers.cmake")
  endif()
endforeach()
if(checked EQUAL 0)
  message(FATAL_ERROR "no header checked under '${SRC_DIR}'")
endif()
if(bad)
  list(JOIN bad "\n" text)
  message(FATAL_ERROR "library headers that include yaml-cpp outside config/ or nlohmann/json outside io/, directly or "
                      "through other headers (write a typed result and an <area>/<concept>_json.h writer, or take a "
                      "forward-declared YamlSection, instead):\n${text}")
endif()
message(STATUS "${checked} headers checked: none outside config/ reaches yaml-cpp (but ${YAML_HOLDERS}), none "
               "outside io/ nlohmann/json")
