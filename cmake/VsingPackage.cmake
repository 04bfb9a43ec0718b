# Installs the libraries and an exported package config so other projects can find_package(vsing).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
# Component Unspecified (the Debian package libvsing-dev): these files and the static libraries, whose
# install(TARGETS) in src/vsing/<area>/ name no component.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/vsing DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT Unspecified
  FILES_MATCHING PATTERN "*.h")
install(EXPORT vsingTargets NAMESPACE vsing:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vsing COMPONENT Unspecified)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/vsingConfig.cmake.in
  ${PROJECT_BINARY_DIR}/vsingConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vsing)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vsingConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/vsingConfig.cmake ${PROJECT_BINARY_DIR}/vsingConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/VsingImportedTargets.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vsing COMPONENT Unspecified)

# Shared files of an installed vsing (see VsingInstallLayout.cmake): the bundled scenarios and point files,
# the analysis scripts that draw the figures (vsing run and vsing.plots use the same ones), the docs and
# the examples (the notebooks among them); with the program (apps/vsing) and its manual pages, component vsing.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/scenarios ${PROJECT_SOURCE_DIR}/data/points
  DESTINATION ${VSING_INSTALL_SHAREDIR}/data COMPONENT vsing)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/analysis/ DESTINATION ${VSING_INSTALL_SHAREDIR}/analysis COMPONENT vsing
  FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT vsing)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs COMPONENT vsing
  FILES_MATCHING PATTERN "*.md")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples COMPONENT vsing
  PATTERN "__pycache__" EXCLUDE PATTERN ".ipynb_checkpoints" EXCLUDE)
include(VsingManPages)

# The Debian packages: `cpack -G DEB` in the build directory writes, as Debian splits a library's source,
#   vsing_<version>_amd64.deb          the command, its manual pages, the scenarios and figure scripts
#                                      (/usr/share/vsing), the docs and notebooks (component vsing);
#   python3-vsing_<version>_amd64.deb  the Python package in lib/python3/dist-packages (component python_deb);
#   libvsing-dev_<version>_amd64.deb   headers, static libraries and the CMake package (component Unspecified),
# installed under /usr whatever the build's CMAKE_INSTALL_PREFIX (CPack re-runs the install rules into a
# staging directory; nothing is rebuilt). Depends: the shared libraries the binary and the module load
# (dpkg-shlibdeps) and, for libvsing-dev, every -dev package that find_package(vsing) loads
# (vsingConfig.cmake.in, VsingImportedTargets.cmake and the exported link interface: GMP, Boost).
# tests/package/check_deb.py checks the three, lintian included.
set(VSING_DEB_MAINTAINER "vsing project <vsing@example.org>" CACHE STRING
  "Maintainer field of the Debian packages (the project's list, not a person)")
set(VSING_DEB_DOC ${PROJECT_BINARY_DIR}/deb-doc)
file(MAKE_DIRECTORY ${VSING_DEB_DOC})
# debian/copyright in the machine-readable format (DEP-5). vsing is GPL-3.0-or-later because it uses CGAL's
# Shape_detection and Surface_mesh packages, which are; LICENSE in the source tree holds the full text.
file(WRITE ${VSING_DEB_DOC}/copyright
"Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/
Upstream-Name: vsing
Upstream-Contact: ${VSING_DEB_MAINTAINER}
Comment: The packages link these Debian 12 libraries or compile their headers in;
 each library's own licence is in /usr/share/doc of its package:
 CGAL 5.5 (Shape_detection, Surface_mesh, Polygon_mesh_processing: GPL-3+;
 kernel and support packages: LGPL-3+), Eigen 3.4 (MPL-2.0), PCL 1.13
 (BSD-3-clause), NLopt 2.7 (LGPL-2.1+ and MIT), SuiteSparse 5.12 (CHOLMOD:
 LGPL-2.1+ and GPL-2+; SPQR: GPL-2+), oneTBB 2021 (Apache-2.0), CLI11 2.1
 (BSD-3-clause), yaml-cpp 0.7 (MIT), nlohmann_json 3.11 (MIT), pybind11 2.10
 (BSD-3-clause), Boost 1.74 (BSL-1.0), GMP 6.2 and MPFR 4.2 (LGPL-3+),
 Open MPI 4.1 (BSD-3-clause). All are compatible with GPL-3.0-or-later.

Files: *
Copyright: 2026 the vsing project
License: GPL-3.0-or-later

License: GPL-3.0-or-later
 This program is free software: you can redistribute it and/or modify it
 under the terms of the GNU General Public License as published by the Free
 Software Foundation, either version 3 of the License, or (at your option)
 any later version.
 .
 This program is distributed in the hope that it will be useful, but WITHOUT
 ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or FITNESS
 FOR A PARTICULAR PURPOSE. See the GNU General Public License for more
 details.
 .
 On Debian systems, the complete text of the GNU General Public License
 version 3 can be found in /usr/share/common-licenses/GPL-3.
")
# A native package's changelog, in the Debian format (dpkg-parsechangelog reads it), compressed with
# gzip -9n as policy asks. The date is fixed so that the package's bytes do not depend on the build day
# (vsing_man_pages.cmake dates the manual pages the same day).
file(WRITE ${VSING_DEB_DOC}/changelog
"vsing (${PROJECT_VERSION}) unstable; urgency=medium

  * Built with CPack from the vsing source tree (cmake/VsingPackage.cmake).

 -- ${VSING_DEB_MAINTAINER}  Sat, 19 Dec 2026 00:00:00 +0000
")
# Each package has its own /usr/share/doc/<package> with the copyright file and the changelog (policy 12.5,
# 12.7); they are part of the packages only, not of a plain `cmake --install`.
set(VSING_DEB_COMPONENTS vsing Unspecified)
if(TARGET vsing_python)
  list(APPEND VSING_DEB_COMPONENTS python_deb)
endif()
set(_vsing_deb_package_vsing vsing)
set(_vsing_deb_package_Unspecified libvsing-dev)
set(_vsing_deb_package_python_deb python3-vsing)
if(VSING_GZIP)
  execute_process(COMMAND ${VSING_GZIP} -9nkf ${VSING_DEB_DOC}/changelog RESULT_VARIABLE _vsing_gz)
  foreach(c ${VSING_DEB_COMPONENTS})
    install(FILES ${VSING_DEB_DOC}/copyright ${VSING_DEB_DOC}/changelog.gz
      DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/${_vsing_deb_package_${c}} COMPONENT ${c} EXCLUDE_FROM_ALL)
  endforeach()
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME vsing)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT ${VSING_DEB_MAINTAINER})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING IGNORE)  # one package per component
set(CPACK_COMPONENTS_ALL ${VSING_DEB_COMPONENTS})  # not `python`: the prefix's own copy of the Python package
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # <package>_<version>_amd64.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${VSING_DEB_MAINTAINER})
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Each description: the synopsis, then the extended description (lines of at most 80 characters, as lintian
# wants). CPACK_PACKAGE_DESCRIPTION_SUMMARY stays unset so that CPack does not prepend one synopsis to all three.
set(_vsing_deb_about "With three image points the stacked interaction matrix of visual servoing
loses rank when the camera centre lies on the cylinder through the points.
vsing maps where that happens and how the Fisher information degrades around
it, recovers the cylinder from sampled poses, runs the closed-loop QP servo of
Agravante and Chaumette (IROS 2017) with an active-vision task, and validates
it in campaigns.")

set(CPACK_DEBIAN_VSING_PACKAGE_NAME vsing)
set(CPACK_DEBIAN_VSING_PACKAGE_SECTION science)
set(CPACK_DEBIAN_VSING_DESCRIPTION "singularities of three-point visual servoing: maps, cylinder, active vision
${_vsing_deb_about}
.
This package holds the vsing command and its manual pages (man vsing,
man vsing-servo, ...), the bundled scenarios and the analysis scripts that draw
the figures in /usr/share/vsing, and the documentation and notebooks.")
# The figures are drawn by /usr/bin/python3 with numpy and matplotlib; report.html needs plotly.
set(CPACK_DEBIAN_VSING_PACKAGE_DEPENDS "python3, python3-numpy, python3-matplotlib")
set(CPACK_DEBIAN_VSING_PACKAGE_RECOMMENDS "python3-plotly")
set(CPACK_DEBIAN_VSING_PACKAGE_SUGGESTS "python3-vsing, libvsing-dev, python3-nbclient, python3-ipykernel, jupyter-notebook")

set(CPACK_DEBIAN_PYTHON_DEB_PACKAGE_NAME python3-vsing)
set(CPACK_DEBIAN_PYTHON_DEB_PACKAGE_SECTION python)
set(CPACK_DEBIAN_PYTHON_DEB_DESCRIPTION "singularities of three-point visual servoing (Python 3)
${_vsing_deb_about}
.
This package holds the Python 3 package vsing (numpy in, numpy out, with the
report's figures in vsing.plots). It finds the scenarios and figure scripts of
the package vsing in /usr/share/vsing.")
# The compiled module is built for one Python minor version (its ABI tag); vsing.plots and vsing.data_dir()
# use /usr/share/vsing from the package vsing of the same version.
set(_vsing_py "${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}")
if(TARGET vsing_python AND Python3_VERSION_MINOR)
  math(EXPR _vsing_py_next "${Python3_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PYTHON_DEB_PACKAGE_DEPENDS
    "vsing (= ${PROJECT_VERSION}), python3 (>= ${_vsing_py}~), python3 (<< ${Python3_VERSION_MAJOR}.${_vsing_py_next}), python3-numpy, python3-matplotlib")
endif()
set(CPACK_DEBIAN_PYTHON_DEB_PACKAGE_RECOMMENDS "python3-plotly")

set(CPACK_DEBIAN_UNSPECIFIED_PACKAGE_NAME libvsing-dev)
set(CPACK_DEBIAN_UNSPECIFIED_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_UNSPECIFIED_DESCRIPTION "singularities of three-point visual servoing (C++ development files)
${_vsing_deb_about}
.
This package holds the headers, the static libraries and the CMake package of
vsing: find_package(vsing) gives the targets vsing::core, vsing::map,
vsing::servo, ... It depends on every development package that the CMake
package loads.")
# What find_package(vsing) needs, package by package: vsingConfig.cmake's find_dependency calls (Eigen3,
# yaml-cpp, nlohmann_json, TBB, NLopt, CGAL, Boost, MPI), VsingImportedTargets.cmake's (SuiteSparse, PCL and
# FLANN headers) and the exported link interface (GMP's libraries, named by path). check_deb.py maps every
# file the consumer's configure finds to its Debian package and checks that these Depends cover them.
set(_vsing_dev_depends libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libtbb-dev libnlopt-cxx-dev libcgal-dev
  libboost-dev libgmp-dev libsuitesparse-dev libpcl-dev libflann-dev)
if(VSING_WITH_MPI)
  list(APPEND _vsing_dev_depends libopenmpi-dev)
endif()
string(REPLACE ";" ", " CPACK_DEBIAN_UNSPECIFIED_PACKAGE_DEPENDS "${_vsing_dev_depends}")
set(CPACK_DEBIAN_UNSPECIFIED_PACKAGE_SHLIBDEPS OFF)  # static libraries only: nothing to scan
set(CPACK_DEBIAN_UNSPECIFIED_PACKAGE_SUGGESTS "vsing")
include(CPack)
