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

# Shared files of an installed vsing (see VsingInstallLayout.cmake): the bundled scenarios and point files,
# the analysis scripts that draw the figures (vsing run and vsing.plots use the same ones), the docs and
# the examples (the notebooks among them).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/scenarios ${PROJECT_SOURCE_DIR}/data/points
  DESTINATION ${VSING_INSTALL_SHAREDIR}/data)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/analysis/ DESTINATION ${VSING_INSTALL_SHAREDIR}/analysis
  FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs FILES_MATCHING PATTERN "*.md")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples
  PATTERN "__pycache__" EXCLUDE PATTERN ".ipynb_checkpoints" EXCLUDE)

# The Debian package: `cpack -G DEB` in the build directory writes vsing_<version>_amd64.deb, installed
# under /usr whatever the build's CMAKE_INSTALL_PREFIX (CPack re-runs the install rules into a staging
# directory; nothing is rebuilt). Depends: the shared libraries the binary and the Python module load
# (dpkg-shlibdeps) and the interpreter with numpy and matplotlib that the package and the figures need.
# The development packages that find_package(vsing) loads in turn (Eigen, CGAL, PCL, ...) are Suggests:
# the command line and `import vsing` do not need them. tests/package/check_deb.py checks the result.
set(VSING_DEB_MAINTAINER "vsing developers <vsing@example.org>")
set(VSING_DEB_DOC ${PROJECT_BINARY_DIR}/deb-doc)
file(MAKE_DIRECTORY ${VSING_DEB_DOC})
file(WRITE ${VSING_DEB_DOC}/copyright
"vsing: singularity maps, cylinder reconstruction and active-vision servoing for three-point visual servoing

Copyright 2026 the vsing developers.
License: no licence has been chosen for vsing yet; until one is, all rights are reserved by its authors.

The package links the Debian 12 libraries named in its Depends: (TBB, yaml-cpp, NLopt, PCL, SuiteSparse,
Open MPI, ...) dynamically and ships none of their code; their licences are in /usr/share/doc of each.
")
# A native package's changelog, in the Debian format (dpkg-parsechangelog reads it), compressed with
# gzip -9n as policy asks. The date is fixed so that the package's bytes do not depend on the build day.
file(WRITE ${VSING_DEB_DOC}/changelog
"vsing (${PROJECT_VERSION}) unstable; urgency=medium

  * Built with CPack from the vsing source tree (cmake/VsingPackage.cmake).

 -- ${VSING_DEB_MAINTAINER}  Sat, 19 Dec 2026 00:00:00 +0000
")
find_program(VSING_GZIP gzip)
if(VSING_GZIP)
  execute_process(COMMAND ${VSING_GZIP} -9nf ${VSING_DEB_DOC}/changelog RESULT_VARIABLE _vsing_gz)
  install(FILES ${VSING_DEB_DOC}/copyright ${VSING_DEB_DOC}/changelog.gz DESTINATION ${CMAKE_INSTALL_DOCDIR}
    COMPONENT deb EXCLUDE_FROM_ALL)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME vsing)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT ${VSING_DEB_MAINTAINER})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "singularities of three-point visual servoing: maps, cylinder, active vision")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # vsing_<version>_amd64.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${VSING_DEB_MAINTAINER})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# The synopsis is CPACK_PACKAGE_DESCRIPTION_SUMMARY; the extended description below (lines of at most 80
# characters, as lintian wants).
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "With three image points the stacked interaction matrix of visual servoing
loses rank when the camera centre lies on the cylinder through the points.
vsing maps where that happens and how the Fisher information degrades around
it, recovers the cylinder from sampled poses, runs the closed-loop QP servo of
Agravante and Chaumette (IROS 2017) with an active-vision task, and validates
it in campaigns. The package holds the vsing command, the Python package vsing
(numpy in, numpy out, with the report's figures in vsing.plots), the static
libraries, headers and CMake package (find_package(vsing)), the scenarios and
analysis scripts in /usr/share/vsing, and the documentation and notebooks.")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-numpy, python3-matplotlib")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libeigen3-dev, libcgal-dev, libnlopt-cxx-dev, libpcl-dev, libsuitesparse-dev, libtbb-dev, libyaml-cpp-dev, nlohmann-json3-dev, libopenmpi-dev, python3-nbclient, python3-ipykernel, jupyter-notebook")
# One package of the default component, Debian's copy of the Python package (python_deb, in
# lib/python3/dist-packages) and the Debian docs (deb); not the prefix's own Python site directory.
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
set(CPACK_COMPONENTS_ALL Unspecified python_deb deb)
set(CPACK_PACKAGE_FILE_NAME vsing_${PROJECT_VERSION}_amd64)
include(CPack)
