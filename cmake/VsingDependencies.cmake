# Every dependency of the chosen stack is found here, once; each is linked only by the targets using it.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(NLopt REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(Threads REQUIRED)

if(VSING_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND)
    message(STATUS "vsing: MPI not found, building without mpirun support")
    set(VSING_WITH_MPI OFF)
  endif()
endif()

# SuiteSparse 5.12 ships neither a CMake config nor a pkg-config file.
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
foreach(_lib cholmod spqr suitesparseconfig)
  find_library(SUITESPARSE_${_lib}_LIBRARY ${_lib} REQUIRED)
endforeach()
if(NOT TARGET SuiteSparse::cholmod)
  add_library(SuiteSparse::cholmod UNKNOWN IMPORTED)
  set_target_properties(SuiteSparse::cholmod PROPERTIES
    IMPORTED_LOCATION ${SUITESPARSE_cholmod_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${SUITESPARSE_INCLUDE_DIR}
    INTERFACE_LINK_LIBRARIES ${SUITESPARSE_suitesparseconfig_LIBRARY})
  add_library(SuiteSparse::spqr UNKNOWN IMPORTED)
  set_target_properties(SuiteSparse::spqr PROPERTIES
    IMPORTED_LOCATION ${SUITESPARSE_spqr_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${SUITESPARSE_INCLUDE_DIR}
    INTERFACE_LINK_LIBRARIES "SuiteSparse::cholmod")
endif()

# PCL: find_package(PCL) drags VTK and Qt into every link line and costs seconds of configure time.
# Imported targets per library keep the link line to what is used (see shared notes, deps.md).
find_path(PCL_INCLUDE_DIR pcl/point_types.h PATH_SUFFIXES pcl-1.13 pcl-1.12 REQUIRED)
find_package(Boost REQUIRED)
find_path(FLANN_INCLUDE_DIR flann/flann.hpp)
foreach(_c common io io_ply search kdtree features sample_consensus segmentation octree)
  find_library(PCL_${_c}_LIBRARY pcl_${_c} REQUIRED)
  if(NOT TARGET vsing_pcl::${_c})
    add_library(vsing_pcl::${_c} UNKNOWN IMPORTED)
    set_target_properties(vsing_pcl::${_c} PROPERTIES
      IMPORTED_LOCATION ${PCL_${_c}_LIBRARY}
      INTERFACE_INCLUDE_DIRECTORIES "${PCL_INCLUDE_DIR};${Boost_INCLUDE_DIRS};${FLANN_INCLUDE_DIR}"
      INTERFACE_LINK_LIBRARIES "Eigen3::Eigen")
  endif()
endforeach()
set_property(TARGET vsing_pcl::io APPEND PROPERTY INTERFACE_LINK_LIBRARIES vsing_pcl::common vsing_pcl::io_ply vsing_pcl::octree)
set_property(TARGET vsing_pcl::kdtree APPEND PROPERTY INTERFACE_LINK_LIBRARIES vsing_pcl::common)
set_property(TARGET vsing_pcl::search APPEND PROPERTY INTERFACE_LINK_LIBRARIES vsing_pcl::kdtree)
set_property(TARGET vsing_pcl::features APPEND PROPERTY INTERFACE_LINK_LIBRARIES vsing_pcl::search)
set_property(TARGET vsing_pcl::sample_consensus APPEND PROPERTY INTERFACE_LINK_LIBRARIES vsing_pcl::common)
set_property(TARGET vsing_pcl::segmentation APPEND PROPERTY INTERFACE_LINK_LIBRARIES vsing_pcl::sample_consensus vsing_pcl::search)

if(VSING_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(VSING_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# An interpreter that imports matplotlib (the python3 first on PATH may not have it).
find_program(VSING_PYTHON NAMES python3 HINTS /usr/bin NO_DEFAULT_PATH)
if(NOT VSING_PYTHON)
  find_program(VSING_PYTHON python3)
endif()
