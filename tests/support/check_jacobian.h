// The generic finite-difference tester every analytic derivative in vsing goes through (Sophus/manif style):
// central differences with step h ≈ ε^(1/3)·scale, compared column by column with a tolerance stated
// relative to the derivative's magnitude.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

namespace vsing::test {

/// Central-difference Jacobian of f: R^n → R^m at x.
inline Eigen::MatrixXd numerical_jacobian(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
                                          const Eigen::VectorXd& x, double h) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd J(f0.size(), x.size());
  for (int j = 0; j < x.size(); ++j) {
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    J.col(j) = (f(xp) - f(xm)) / (2 * h);
  }
  return J;
}

/// Default step: cube root of ε (optimal for central differences, truncation O(h²) ≈ rounding ε/h).
inline double default_fd_step() { return std::cbrt(std::numeric_limits<double>::epsilon()); }

/// Asserts ‖J_analytic − J_numeric‖_max ≤ rtol · max(1, ‖J_numeric‖_max). With h = ε^(1/3) the central
/// difference error is ~ε^(2/3) ≈ 4e-11 times the third derivative's scale; rtol = 1e-6 leaves room for
/// curvature without hiding a wrong term (a wrong term is O(1) relative).
inline ::testing::AssertionResult check_jacobian(const std::string& what, const Eigen::MatrixXd& J_analytic,
                                                 const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
                                                 const Eigen::VectorXd& x, double rtol = 1e-6,
                                                 double h = default_fd_step()) {
  const Eigen::MatrixXd J_num = numerical_jacobian(f, x, h);
  if (J_num.rows() != J_analytic.rows() || J_num.cols() != J_analytic.cols())
    return ::testing::AssertionFailure() << what << ": size " << J_analytic.rows() << "x" << J_analytic.cols()
                                         << " but the numerical Jacobian is " << J_num.rows() << "x" << J_num.cols();
  const double scale = std::max(1.0, J_num.cwiseAbs().maxCoeff());
  const double err = (J_analytic - J_num).cwiseAbs().maxCoeff();
  if (err <= rtol * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << what << ": max |analytic - numeric| = " << err << " > " << rtol * scale
                                       << "\nanalytic:\n" << J_analytic << "\nnumeric:\n" << J_num;
}

}  // namespace vsing::test
