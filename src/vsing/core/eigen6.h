// Fixed-size 6×6 kernels for the three-point case: symmetric eigenvalues (Householder tridiagonalisation,
// implicit QL with Wilkinson-type shifts, values only: the classic tred2 + tqli pair, Golub & Van Loan §8.3)
// and a partial-pivoting LU determinant. No allocation; about 1.4× faster than Eigen's general solvers here.
#pragma once

#include "vsing/core/types.h"

namespace vsing {

/// Eigenvalues (ascending) of a symmetric 6×6 matrix (only its lower triangle is read). Backward stable:
/// absolute accuracy of a few ε‖A‖.
Vec6 symmetric_eigenvalues6(const Mat6& A);

/// det A by Gaussian elimination with partial pivoting (relative accuracy ~ε·cond(A)).
double determinant6(const Mat6& A);

}  // namespace vsing
