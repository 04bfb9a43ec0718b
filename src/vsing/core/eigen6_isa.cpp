// The batched 6×6 kernels for one instruction set: CMake compiles this file once per set, with
// VSING_EIGEN6_ISA naming it (generic, avx2, avx512) and the matching -march. A lane group is several
// independent register-wide vectors in lockstep (GCC lowers vectors wider than a register element by
// element, which is slower than scalar code): several QL chains in flight hide the latency of the
// divisions. Measured on an AMD EPYC (Zen 4, medians of 10): AVX-512 2 × 8 lanes; AVX2 4 × 4 lanes
// (1.14× over 2 × 4 for the metrics); generic 4 × 2 lanes (1.1× over 2 × 2).
#include <cstring>

#include "vsing/core/eigen6_kernels.h"
#include "vsing/core/eigen6_lanes.h"

#define VSING_CAT2(a, b) a##b
#define VSING_CAT(a, b) VSING_CAT2(a, b)
#define VSING_STR2(a) #a
#define VSING_STR(a) VSING_STR2(a)

namespace vsing::detail {

namespace {

#if defined(__AVX512F__)  // a 32-lane group (4 × 8) was no faster
using V = Twin<Vector<8>>;
#elif defined(__AVX__)
using V = Twin<Twin<Vector<4>>>;
#else
using V = Twin<Twin<Vector<2>>>;
#endif
constexpr int kN = V::kWidth;
static_assert(kLanes6 % kN == 0, "a batch is a whole number of vectors");
using D = V::D;

// Lanes [g·N, g·N + N) of a batch, as vectors.
void gather(const double (&a)[6][6][kLanes6], int g, D (&out)[6][6]) {
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) std::memcpy(&out[i][j], &a[i][j][g * kN], sizeof(D));  // D: kN contiguous doubles
}
void scatter(const D& x, int g, double (&out)[kLanes6]) { std::memcpy(&out[g * kN], &x, sizeof(D)); }

void eigenvalues(const double (&a)[6][6][kLanes6], double (&ev)[6][kLanes6]) {
  for (int g = 0; g < kLanes6 / kN; ++g) {
    D m[6][6], out[6];
    gather(a, g, m);
    eigenvalues_lanes<V>(m, out);
    for (int i = 0; i < 6; ++i) scatter(out[i], g, ev[i]);
  }
}

void determinant(const double (&a)[6][6][kLanes6], double (&det)[kLanes6]) {
  for (int g = 0; g < kLanes6 / kN; ++g) {
    D m[6][6];
    gather(a, g, m);
    scatter(determinant_lanes<V>(m), g, det);
  }
}

void singular_values(const double (&L)[6][6][kLanes6], double (&sigma)[6][kLanes6], double (&det)[kLanes6]) {
  for (int g = 0; g < kLanes6 / kN; ++g) {
    D m[6][6], s[6], d;
    gather(L, g, m);
    singular_values_lanes<V>(m, s, d);
    for (int i = 0; i < 6; ++i) scatter(s[i], g, sigma[i]);
    scatter(d, g, det);
  }
}

}  // namespace

extern const Eigen6Kernels VSING_CAT(kEigen6, VSING_EIGEN6_ISA_NAME) = {VSING_STR(VSING_EIGEN6_ISA), eigenvalues, determinant,
                                                                       singular_values};

}  // namespace vsing::detail
