# vsing: singularity maps, cylinder reconstruction and active-vision servoing for three-point visual servoing.
cmake_minimum_required(VERSION 3.24)
project(vsing VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VSING_BUILD_TESTS "Build the test suite" ON)
option(VSING_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(VSING_WITH_MPI "Build MPI support into vsing sweep" ON)
option(VSING_BUILD_PYTHON "Build the Python package vsing (pybind11)" ON)
option(VSING_BUILD_FUZZ "Build the libFuzzer targets (clang; see the fuzz preset and docs/robustness.md)" OFF)

# ccache, where installed, makes rebuilds and parallel checkouts cheap; it changes no output.
find_program(VSING_CCACHE ccache)
if(VSING_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${VSING_CCACHE})
endif()

# lld, where installed (.ci/packages.txt lists it), links in a fifth of GNU ld's CPU time (the ~150 test programs
# each link the libraries with CGAL, PCL and Boost); the programs are the same. -DVSING_USE_LLD=OFF keeps GNU ld.
option(VSING_USE_LLD "Link with lld when the compiler can use it" ON)
if(VSING_USE_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX "-fuse-ld=lld" VSING_HAVE_LLD)
  if(VSING_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)  # before the libraries: their INSTALL_INTERFACE include dir needs it
include(VsingInstallLayout)  # where the installed programs find data/ and analysis/
include(VsingDependencies)
include(VsingWarnings)

add_subdirectory(src)
add_subdirectory(apps)

if(VSING_BUILD_TESTS)
  enable_testing()
endif()
if(VSING_BUILD_PYTHON)
  add_subdirectory(python)  # after enable_testing(): it registers the pytest suite; before tests/, which test it
endif()
if(VSING_BUILD_TESTS)
  add_subdirectory(tests)
elseif(VSING_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(VsingPackage)
