// Fixed-size 6×6 kernels for the three-point case: symmetric eigenvalues (Householder tridiagonalisation,
// then the root-free implicit QL of Pal, Walker and Kahan with Wilkinson-type shifts, values only, as in
// LAPACK dsterf; Golub & Van Loan §8.3),
// a partial-pivoting LU determinant, and the singular values of L built on them. No allocation.
//
// Each kernel also comes batched over kLanes6 lane-interleaved matrices, which is what sweeps use: the lanes
// run in lockstep in vector registers, so one QL chain's square-root and division latencies overlap with
// the others'. The batched kernels are compiled for several instruction sets and picked at run time
// (eigen6_isa()); a lane's result is bit for bit the one-matrix result of the same matrix, whatever the
// other lanes hold and whichever instruction set runs.
#pragma once

#include "vsing/core/eigen6_kernels.h"
#include "vsing/core/types.h"

namespace vsing {

/// kLanes6 6×6 matrices, lane-interleaved: a[i][j][k] is entry (i, j) of matrix k.
struct Batch6 {
  alignas(64) double a[6][6][kLanes6];
  void set(int lane, const Mat6& A) {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) a[i][j][lane] = A(i, j);
  }
};
/// kLanes6 6-vectors, lane-interleaved: v[i][k] is entry i of vector k.
struct Batch6Vec {
  alignas(64) double v[6][kLanes6];
};

/// Eigenvalues (ascending) of a symmetric 6×6 matrix (only its lower triangle is read). Backward stable:
/// absolute accuracy of a few ε‖A‖, for entries of magnitude within 1e±100 (the QL works on squared
/// off-diagonals; the matrices of vsing are far inside).
Vec6 symmetric_eigenvalues6(const Mat6& A);
/// The same for every lane of a batch (ev.v[i][k]: eigenvalue i of matrix k).
void symmetric_eigenvalues6(const Batch6& A, Batch6Vec& ev);

/// det A by Gaussian elimination with partial pivoting (relative accuracy ~ε·cond(A)).
double determinant6(const Mat6& A);
/// The same for every lane of a batch.
void determinant6(const Batch6& A, double (&det)[kLanes6]);

/// Singular values (descending) of a square 6×6 matrix: σ1..σ5 are square roots of the eigenvalues of
/// AᵀA, and σ6 = |det A| / (σ1⋯σ5) with det A from the pivoted LU (returned in `det_out`), so σ6 keeps a
/// relative accuracy of about ε·cond(A) instead of ε·cond(A)² next to the cylinder.
Vec6 singular_values6(const Mat6& A, double* det_out = nullptr);
/// The same for every lane of a batch (sigma.v[i][k]: σ_{i+1} of matrix k).
void singular_values6(const Batch6& A, Batch6Vec& sigma, double (&det)[kLanes6]);

/// The instruction set the batched kernels run on here: "avx512", "avx2" or "generic". The best one the CPU
/// supports, unless the environment variable VSING_ISA names a lower one.
const char* eigen6_isa();

}  // namespace vsing
