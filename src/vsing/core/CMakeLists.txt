# The core model: Eigen only, fixed-size in the hot paths.
vsing_add_library(core
  SOURCES schema.cpp pose.cpp projection.cpp interaction.cpp fisher.cpp metrics.cpp metric_gradient.cpp cylinder.cpp singular_locus.cpp evaluate.cpp eigen6.cpp
          p3p.cpp exact_poly.cpp camera.cpp cancel.cpp format_number.cpp noise_range.cpp
  DEPS Eigen3::Eigen)
install(TARGETS vsing_core EXPORT vsingTargets)
# exact_poly.cpp (the certified P3P, the singular set): GMP's C++ interface (libgmp-dev, already needed by CGAL).
find_library(VSING_GMPXX_LIBRARY gmpxx REQUIRED)
find_library(VSING_GMP_LIBRARY gmp REQUIRED)
target_link_libraries(vsing_core PUBLIC ${VSING_GMPXX_LIBRARY} ${VSING_GMP_LIBRARY})

# The 6×6 kernels must give the same bytes for one matrix and for a vectorised batch: no contraction into
# FMA, and no errno side effect on sqrt (which keeps it out of vector code).
set(VSING_EIGEN6_FLAGS -ffp-contract=off -fno-math-errno)
set_source_files_properties(eigen6.cpp metrics.cpp PROPERTIES COMPILE_OPTIONS "${VSING_EIGEN6_FLAGS}")

# The batched kernels, compiled once per instruction set and chosen at run time (eigen6.cpp): the build's
# baseline everywhere, plus x86-64-v3 (AVX2) and x86-64-v4 (AVX-512) on x86-64 with GCC or Clang.
set(VSING_EIGEN6_ISAS "generic;Generic;")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  list(APPEND VSING_EIGEN6_ISAS "avx2;Avx2;-march=x86-64-v3" "avx512;Avx512;-march=x86-64-v4")
endif()
list(LENGTH VSING_EIGEN6_ISAS n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 3)
  math(EXPR i1 "${i} + 1")
  math(EXPR i2 "${i} + 2")
  list(GET VSING_EIGEN6_ISAS ${i} isa)
  list(GET VSING_EIGEN6_ISAS ${i1} isa_name)
  list(GET VSING_EIGEN6_ISAS ${i2} isa_flags)
  add_library(vsing_core_eigen6_${isa} OBJECT eigen6_isa.cpp)
  set_target_properties(vsing_core_eigen6_${isa} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(vsing_core_eigen6_${isa} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(vsing_core_eigen6_${isa} PRIVATE VSING_EIGEN6_ISA=${isa} VSING_EIGEN6_ISA_NAME=${isa_name})
  target_compile_options(vsing_core_eigen6_${isa} PRIVATE ${VSING_EIGEN6_FLAGS} ${isa_flags})
  target_link_libraries(vsing_core_eigen6_${isa} PRIVATE vsing_warnings)
  target_sources(vsing_core PRIVATE $<TARGET_OBJECTS:vsing_core_eigen6_${isa}>)
endforeach()
