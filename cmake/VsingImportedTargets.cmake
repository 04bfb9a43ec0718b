# Imported targets for the dependencies that ship no CMake package of their own (SuiteSparse 5.12) or
# whose package is too heavy to load (PCL drags VTK and Qt in): used by the build, and installed beside
# vsingConfig.cmake so that find_package(vsing) consumers get the same targets.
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
# Imported targets per library keep the link line to what is used (find_package(PCL) would drag VTK and Qt into every link line).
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

