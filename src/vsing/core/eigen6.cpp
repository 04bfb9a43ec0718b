// Fixed-size symmetric eigenvalues, determinant and singular values of 6×6 matrices: the one-matrix entry
// points (the templates of eigen6_lanes.h over one lane) and the run-time choice of the batched kernels.
#include "vsing/core/eigen6.h"

#include <cstdlib>
#include <string>

#include "vsing/core/eigen6_lanes.h"

namespace vsing {

namespace {

using Lane = detail::Scalar;

void load(const Mat6& A, double (&a)[6][6]) {
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) a[i][j] = A(i, j);
}

const detail::Eigen6Kernels& pick_kernels() {
  const char* env = std::getenv("VSING_ISA");
  const std::string want = env ? env : "";
  if (!want.empty() && want != "avx512" && want != "avx2" && want != "generic")
    throw Error("environment variable VSING_ISA='" + want + "': expected avx512, avx2 or generic (or unset)");
#if defined(__x86_64__)  // built for x86-64 with GCC or Clang (src/vsing/core/CMakeLists.txt)
  __builtin_cpu_init();
  const bool v4 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                  __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl") &&
                  __builtin_cpu_supports("avx512cd");
#if defined(__clang__) && __clang_major__ < 15
  const bool f16c = true;  // clang 14's __builtin_cpu_supports knows no "f16c"; every AVX2 CPU has it
#else
  const bool f16c = __builtin_cpu_supports("f16c");
#endif
  const bool v3 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi") &&
                  __builtin_cpu_supports("bmi2") && f16c;
  // VSING_ISA is a ceiling: the best set at or below it that the CPU has.
  if (v4 && v3 && (want.empty() || want == "avx512")) return detail::kEigen6Avx512;
  if (v3 && want != "generic") return detail::kEigen6Avx2;
#endif
  return detail::kEigen6Generic;
}

const detail::Eigen6Kernels& kernels() {
  static const detail::Eigen6Kernels& k = pick_kernels();
  return k;
}

}  // namespace

Vec6 symmetric_eigenvalues6(const Mat6& A) {
  double a[6][6], ev[6];
  load(A, a);
  detail::eigenvalues_lanes<Lane>(a, ev);
  return Vec6(ev);
}

double determinant6(const Mat6& A) {
  double a[6][6];
  load(A, a);
  return detail::determinant_lanes<Lane>(a);
}

Vec6 singular_values6(const Mat6& A, double* det_out) {
  double a[6][6], s[6], det;
  load(A, a);
  detail::singular_values_lanes<Lane>(a, s, det);
  if (det_out) *det_out = det;
  return Vec6(s);
}

void symmetric_eigenvalues6(const Batch6& A, Batch6Vec& ev) { kernels().eigenvalues(A.a, ev.v); }

void determinant6(const Batch6& A, double (&det)[kLanes6]) { kernels().determinant(A.a, det); }

void singular_values6(const Batch6& A, Batch6Vec& sigma, double (&det)[kLanes6]) {
  kernels().singular_values(A.a, sigma.v, det);
}

const char* eigen6_isa() { return kernels().isa; }

}  // namespace vsing
