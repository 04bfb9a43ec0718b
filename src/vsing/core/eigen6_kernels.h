// The batched 6×6 kernels of eigen6.h as compiled for one instruction set (eigen6_isa.cpp, built once per
// set), and the table eigen6.cpp dispatches through at run time. Eigen-free: see eigen6_lanes.h.
#pragma once

namespace vsing {

/// Matrices per batch: 16 doubles, 2 AVX-512, 4 AVX2 or 8 SSE2 registers, run as independent chains in
/// lockstep (eigen6_isa.cpp); measured: 16 lanes 1.4× faster than 8 per matrix with AVX-512, 32 no better.
inline constexpr int kLanes6 = 16;

namespace detail {

/// The batched kernels compiled for one instruction set; lanes interleaved as in Batch6.
struct Eigen6Kernels {
  const char* isa;  ///< "avx512" (x86-64-v4), "avx2" (x86-64-v3) or "generic" (the build's baseline)
  void (*eigenvalues)(const double (&a)[6][6][kLanes6], double (&ev)[6][kLanes6]);
  void (*determinant)(const double (&a)[6][6][kLanes6], double (&det)[kLanes6]);
  void (*singular_values)(const double (&L)[6][6][kLanes6], double (&sigma)[6][kLanes6], double (&det)[kLanes6]);
};

extern const Eigen6Kernels kEigen6Generic;
#if defined(__x86_64__)  // built for x86-64 with GCC or Clang (src/vsing/core/CMakeLists.txt)
extern const Eigen6Kernels kEigen6Avx2;
extern const Eigen6Kernels kEigen6Avx512;
#endif

}  // namespace detail
}  // namespace vsing
