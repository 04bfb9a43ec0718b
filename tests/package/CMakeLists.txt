# The exported package: install the build into a temporary prefix, then configure, build and run a consumer
# project that uses find_package(vsing). Expected output 0.25: the circumradius of the 3-4-5 right
# triangle scaled by 0.1 (hypotenuse 0.5 / 2).
add_test(NAME Package.FindPackageConsumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package-test -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(Package.FindPackageConsumer PROPERTIES TIMEOUT 300 RESOURCE_LOCK vsing_install)
