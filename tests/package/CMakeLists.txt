# The exported package: install the build into a temporary prefix, then configure, build and run a consumer
# project that uses find_package(vsing). Expected output 0.25: the circumradius of the 3-4-5 right
# triangle scaled by 0.1 (hypotenuse 0.5 / 2).
# The consumer is built with this build's compiler and its link flags: the libraries of a sanitizer build
# (asan preset) need the sanitizer runtimes at link time, as any consumer of them would.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _vsing_cfg)
string(STRIP "${CMAKE_EXE_LINKER_FLAGS} ${CMAKE_EXE_LINKER_FLAGS_${_vsing_cfg}}" _vsing_consumer_link)
add_test(NAME Package.FindPackageConsumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DCONSUMER_CXX=${CMAKE_CXX_COMPILER} "-DCONSUMER_LINK_FLAGS=${_vsing_consumer_link}"
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package-test -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(Package.FindPackageConsumer PROPERTIES TIMEOUT 300 RESOURCE_LOCK vsing_install)

# The Debian packages vsing, python3-vsing and libvsing-dev (cmake/VsingPackage.cmake): cpack -G DEB from this
# build (after `all`, which writes the manual pages), their control fields and files, the manual pages against
# the commands' --help, the unpacked copies' vsing run and import vsing, find_package(vsing) from libvsing-dev
# alone with its Depends checked against what the consumer found, and lintian with no error and no warning
# (check_deb.py says why each step's environment is what it is).
if(VSING_BUILD_PYTHON AND CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME Package.DebianPackage
    COMMAND ${VSING_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.py ${PROJECT_BINARY_DIR} ${PROJECT_VERSION}
            ${CMAKE_CURRENT_BINARY_DIR}/deb-test ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CXX_COMPILER}
            ${CMAKE_COMMAND} ${CMAKE_CPACK_COMMAND})
  set_tests_properties(Package.DebianPackage PROPERTIES TIMEOUT 600 RESOURCE_LOCK vsing_install)
endif()
