# One library per area, in data-flow order: core → runtime → io → singular → config → export → map / reconstruct / servo →
# validate / temporal.
# vsing_add_library(NAME SOURCES ... DEPS ...) makes vsing_NAME with the alias vsing::NAME.
function(vsing_add_library name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(vsing_${name} ${A_SOURCES})
  add_library(vsing::${name} ALIAS vsing_${name})
  set_target_properties(vsing_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(vsing_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(vsing_${name} PUBLIC ${A_DEPS} PRIVATE ${A_PRIVATE_DEPS} $<BUILD_INTERFACE:vsing_warnings>)
endfunction()

foreach(area core runtime io singular config export map reconstruct servo validate temporal)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
