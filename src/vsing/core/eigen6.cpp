// Fixed-size symmetric eigenvalues and determinant of 6×6 matrices.
#include "vsing/core/eigen6.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vsing {

Vec6 symmetric_eigenvalues6(const Mat6& A) {
  constexpr int n = 6;
  double a[n][n];
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) a[i][j] = A(i, j);
  double d[n], e[n];
  // Householder reduction to tridiagonal form (lower triangle, rows n-1 .. 1).
  for (int i = n - 1; i > 0; --i) {
    const int l = i - 1;
    double h = 0.0;
    if (l > 0) {
      double scale = 0.0;
      for (int k = 0; k <= l; ++k) scale += std::abs(a[i][k]);
      if (scale == 0.0) {
        e[i] = a[i][l];
      } else {
        const double inv_scale = 1.0 / scale;
        for (int k = 0; k <= l; ++k) {
          a[i][k] *= inv_scale;
          h += a[i][k] * a[i][k];
        }
        double f = a[i][l];
        const double g = f >= 0.0 ? -std::sqrt(h) : std::sqrt(h);
        e[i] = scale * g;
        h -= f * g;
        a[i][l] = f - g;
        f = 0.0;
        const double inv_h = 1.0 / h;
        double p[n];
        for (int j = 0; j <= l; ++j) {
          double gg = 0.0;
          for (int k = 0; k <= j; ++k) gg += a[j][k] * a[i][k];
          for (int k = j + 1; k <= l; ++k) gg += a[k][j] * a[i][k];
          p[j] = gg * inv_h;
          f += p[j] * a[i][j];
        }
        const double hh = f / (h + h);
        for (int j = 0; j <= l; ++j) {
          const double fj = a[i][j];
          const double gj = p[j] - hh * fj;
          p[j] = gj;
          for (int k = 0; k <= j; ++k) a[j][k] -= fj * p[k] + gj * a[i][k];
        }
      }
    } else {
      e[i] = a[i][l];
    }
    d[i] = h;
  }
  // d now holds the diagonal of the tridiagonal matrix once the transformations are applied to it.
  for (int i = 0; i < n; ++i) d[i] = a[i][i];
  // Implicit QL on (d, e), values only.
  for (int i = 1; i < n; ++i) e[i - 1] = e[i];
  e[n - 1] = 0.0;
  for (int l = 0; l < n; ++l) {
    int iter = 0, m;
    do {
      for (m = l; m < n - 1; ++m) {
        const double dd = std::abs(d[m]) + std::abs(d[m + 1]);
        if (std::abs(e[m]) <= std::numeric_limits<double>::epsilon() * dd) break;
      }
      if (m != l) {
        if (++iter > 60) break;  // does not happen for finite input; keeps NaN input from looping
        double g = (d[l + 1] - d[l]) / (2.0 * e[l]);
        double r = std::sqrt(g * g + 1.0);
        g = d[m] - d[l] + e[l] / (g + (g >= 0 ? std::abs(r) : -std::abs(r)));
        double s = 1.0, c = 1.0, p = 0.0;
        int i;
        for (i = m - 1; i >= l; --i) {
          double f = s * e[i];
          const double b = c * e[i];
          // sqrt instead of std::hypot (several times slower): G = LᵀL of image-point Jacobians has
          // entries far from overflow (|G| < 1e150 is needed).
          e[i + 1] = (r = std::sqrt(f * f + g * g));
          if (r == 0.0) {
            d[i + 1] -= p;
            e[m] = 0.0;
            break;
          }
          const double inv_r = 1.0 / r;
          s = f * inv_r;
          c = g * inv_r;
          g = d[i + 1] - p;
          r = (d[i] - g) * s + 2.0 * c * b;
          d[i + 1] = g + (p = s * r);
          g = c * r - b;
        }
        if (r == 0.0 && i >= l) continue;
        d[l] -= p;
        e[l] = g;
        e[m] = 0.0;
      }
    } while (m != l);
  }
  Vec6 ev;
  for (int i = 0; i < n; ++i) ev[i] = d[i];
  std::sort(ev.data(), ev.data() + n);
  return ev;
}

double determinant6(const Mat6& A) {
  double a[6][6];
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) a[i][j] = A(i, j);
  double det = 1.0;
  for (int k = 0; k < 6; ++k) {
    int p = k;
    for (int i = k + 1; i < 6; ++i)
      if (std::abs(a[i][k]) > std::abs(a[p][k])) p = i;
    if (a[p][k] == 0.0) return 0.0;
    if (p != k) {
      for (int j = k; j < 6; ++j) std::swap(a[k][j], a[p][j]);
      det = -det;
    }
    det *= a[k][k];
    const double inv = 1.0 / a[k][k];
    for (int i = k + 1; i < 6; ++i) {
      const double f = a[i][k] * inv;
      for (int j = k + 1; j < 6; ++j) a[i][j] -= f * a[k][j];
    }
  }
  return det;
}

}  // namespace vsing
