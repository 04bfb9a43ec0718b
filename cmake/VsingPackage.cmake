# Installs the libraries and an exported package config so other projects can find_package(vsing).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/vsing DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(EXPORT vsingTargets NAMESPACE vsing:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vsing)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/vsingConfig.cmake.in
  ${PROJECT_BINARY_DIR}/vsingConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vsing)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vsingConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/vsingConfig.cmake ${PROJECT_BINARY_DIR}/vsingConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/VsingImportedTargets.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vsing)
