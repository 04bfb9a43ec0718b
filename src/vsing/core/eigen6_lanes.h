// The 6×6 kernels of eigen6.h written once over a lane type: `Scalar` (one matrix), `Vector<N>` (N
// matrices in lockstep, one per lane of a GCC vector) or `Twin<V>` (two V's side by side). Every lane runs the exact operation sequence of the
// one-matrix algorithm (branches become per-lane selects, data-dependent loop bounds become masks), so a
// lane's result does not depend on its neighbours or on N; with only correctly rounded IEEE operations (no
// FMA contraction: every includer is compiled with -ffp-contract=off) the bytes are the same for one matrix
// or a batch, on SSE2, AVX2 or AVX-512.
//
// Internal to vsing::core. Eigen-free on purpose: eigen6_isa.cpp includes it under several -march flags,
// and Eigen's inline functions must not be compiled with different flags in one program (ODR). Everything
// here has internal linkage for the same reason.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

namespace vsing::detail {
namespace {  // NOLINT(google-build-namespaces): one copy per instruction set, see above

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// One lane: a double, its mask a bool.
struct Scalar {
  static constexpr int kWidth = 1;
  using D = double;
  using M = bool;
  static D splat(double x) { return x; }
  static D sqrt(D x) { return std::sqrt(x); }
  static D abs(D x) { return std::abs(x); }
  static D sel(M m, D a, D b) { return m ? a : b; }
  static bool any(M m) { return m; }
  static double max(D x) { return x; }
};

/// N lanes: a GCC vector of N doubles, N the width of the target's registers (wider vectors are lowered
/// element by element by GCC, which is slower than scalar code).
// (GCC ignores vector_size with a size that depends on a template parameter: one typedef per width.)
template <int N>
struct VectorTypes;
template <>
struct VectorTypes<2> {
  typedef double D __attribute__((vector_size(16)));
  typedef std::int64_t M __attribute__((vector_size(16)));
};
template <>
struct VectorTypes<4> {
  typedef double D __attribute__((vector_size(32)));
  typedef std::int64_t M __attribute__((vector_size(32)));
};
template <>
struct VectorTypes<8> {
  typedef double D __attribute__((vector_size(64)));
  typedef std::int64_t M __attribute__((vector_size(64)));
};

template <int N>
struct Vector {
  static constexpr int kWidth = N;
  using D = typename VectorTypes<N>::D;
  using M = typename VectorTypes<N>::M;
  static D splat(double x) {
    D r;
    for (int k = 0; k < N; ++k) r[k] = x;
    return r;
  }
  static D sqrt(D x) {
    for (int k = 0; k < N; ++k) x[k] = std::sqrt(x[k]);
    return x;
  }
  static D abs(D x) { return (D)((M)x & std::numeric_limits<std::int64_t>::max()); }
  static D sel(M m, D a, D b) { return m ? a : b; }
  // Branch-free reductions (a branch per lane mispredicts).
  static bool any(M m) {
    std::int64_t r = 0;
    for (int k = 0; k < N; ++k) r |= m[k];
    return r != 0;
  }
  static double max(D x) {
    double r = x[0];
    for (int k = 1; k < N; ++k) r = x[k] > r ? x[k] : r;
    return r;
  }
};

/// Two independent vectors of V0 in lockstep: twice the lanes, and two dependency chains in flight, which
/// hides the latency of the square roots and divisions of the QL rotations (one vector is latency-bound).
template <class V0>
struct Twin {
  static constexpr int kWidth = 2 * V0::kWidth;
  using B = typename V0::D;
  using BM = typename V0::M;
  struct M {
    BM lo, hi;
    friend M operator&(M a, M b) { return {a.lo & b.lo, a.hi & b.hi}; }
    friend M operator|(M a, M b) { return {a.lo | b.lo, a.hi | b.hi}; }
    friend M operator!(M a) { return {!a.lo, !a.hi}; }
  };
  struct D {
    B lo, hi;
    friend D operator+(D a, D b) { return {a.lo + b.lo, a.hi + b.hi}; }
    friend D operator-(D a, D b) { return {a.lo - b.lo, a.hi - b.hi}; }
    friend D operator*(D a, D b) { return {a.lo * b.lo, a.hi * b.hi}; }
    friend D operator/(D a, D b) { return {a.lo / b.lo, a.hi / b.hi}; }
    friend D operator-(D a) { return {-a.lo, -a.hi}; }
    D& operator+=(D b) { return *this = *this + b; }
    D& operator-=(D b) { return *this = *this - b; }
    D& operator*=(D b) { return *this = *this * b; }
    friend M operator<(D a, D b) { return {a.lo < b.lo, a.hi < b.hi}; }
    friend M operator<=(D a, D b) { return {a.lo <= b.lo, a.hi <= b.hi}; }
    friend M operator>(D a, D b) { return {a.lo > b.lo, a.hi > b.hi}; }
    friend M operator>=(D a, D b) { return {a.lo >= b.lo, a.hi >= b.hi}; }
    friend M operator==(D a, D b) { return {a.lo == b.lo, a.hi == b.hi}; }
    friend M operator!=(D a, D b) { return {a.lo != b.lo, a.hi != b.hi}; }
  };
  static D splat(double x) { return {V0::splat(x), V0::splat(x)}; }
  static D sqrt(D x) { return {V0::sqrt(x.lo), V0::sqrt(x.hi)}; }
  static D abs(D x) { return {V0::abs(x.lo), V0::abs(x.hi)}; }
  static D sel(M m, D a, D b) { return {V0::sel(m.lo, a.lo, b.lo), V0::sel(m.hi, a.hi, b.hi)}; }
  static bool any(M m) { return V0::any(m.lo | m.hi); }
  static double max(D x) { return V0::max(V0::sel(x.lo > x.hi, x.lo, x.hi)); }
};


/// tred2 (Householder to tridiagonal, values only) + root-free QL (Pal–Walker–Kahan, as LAPACK dsterf), eigenvalues
/// ascending (a sorting network). a: the lower triangle of the matrix, overwritten.
template <class V>
void eigenvalues_lanes(typename V::D (&a)[6][6], typename V::D (&ev)[6]) {
  using D = typename V::D;
  using M = typename V::M;
  constexpr int n = 6;
  const D zero = V::splat(0.0), one = V::splat(1.0), two = V::splat(2.0);
  D d[n], e[n];
  // Householder reduction to tridiagonal form (lower triangle, rows n-1 .. 1). A lane whose row is exactly
  // zero left of the diagonal keeps its values (`null`), as the one-matrix algorithm skips that row.
  for (int i = n - 1; i > 0; --i) {
    const int l = i - 1;
    if (l == 0) {
      e[i] = a[i][l];
      continue;
    }
    D scale = zero, h = zero;
    for (int c = 0; c <= l; ++c) scale += V::abs(a[i][c]);
    const M null = scale == zero;
    const D inv_scale = one / scale;
    for (int c = 0; c <= l; ++c) {
      const D t = a[i][c] * inv_scale;
      a[i][c] = V::sel(null, a[i][c], t);
      h += V::sel(null, zero, t * t);
    }
    const D f0 = a[i][l];
    const D sq = V::sqrt(h);
    const D g0 = V::sel(f0 >= zero, -sq, sq);
    e[i] = V::sel(null, a[i][l], scale * g0);
    h -= f0 * g0;
    a[i][l] = V::sel(null, a[i][l], f0 - g0);
    const D inv_h = one / h;
    D p[n], f = zero;
    for (int j = 0; j <= l; ++j) {
      D gg = zero;
      for (int c = 0; c <= j; ++c) gg += a[j][c] * a[i][c];
      for (int c = j + 1; c <= l; ++c) gg += a[c][j] * a[i][c];
      p[j] = gg * inv_h;
      f += p[j] * a[i][j];
    }
    const D hh = f / (h + h);
    for (int j = 0; j <= l; ++j) {
      const D fj = a[i][j];
      const D gj = p[j] - hh * fj;
      p[j] = gj;
      for (int c = 0; c <= j; ++c) a[j][c] = V::sel(null, a[j][c], a[j][c] - (fj * p[c] + gj * a[i][c]));
    }
  }
  for (int i = 0; i < n; ++i) d[i] = a[i][i];
  for (int i = 1; i < n; ++i) e[i - 1] = e[i];
  e[n - 1] = zero;

  // Root-free implicit QL on (d, e²): the Pal–Walker–Kahan variant (LAPACK dsterf, QL branch), which
  // needs no square root in the rotation chain: two divisions per rotation instead of a square root and a
  // division, on the critical path of every iteration. Per lane: m is the first negligible off-diagonal at
  // or after l (|e_m| ≤ ε(|d_m| + |d_m+1|), tqli's test, squared); a 2×2 block left at the top is solved in
  // closed form (dlae2); otherwise the lane iterates (at most 60 times: finite input needs a few, NaN
  // input must not loop).
  D e2[n];
  for (int i = 0; i < n; ++i) e2[i] = e[i] * e[i];
  const D eps2 = V::splat(kEps * kEps), half = V::splat(0.5);
  for (int l = 0; l < n; ++l) {
    D iter = zero;
    M done = zero != zero;
    for (;;) {
      D m = V::splat(n - 1);
      for (int mm = n - 2; mm >= l; --mm) {
        const D dd = V::abs(d[mm]) + V::abs(d[mm + 1]);
        m = V::sel(e2[mm] <= eps2 * (dd * dd), V::splat(mm), m);
      }
      for (int mm = l; mm < n - 1; ++mm) e2[mm] = V::sel((!done) & (m == V::splat(mm)), zero, e2[mm]);
      done = done | (m == V::splat(l));
      if (l + 1 < n) {
        // dlae2 on [[d_l, e_l], [e_l, d_l+1]]: rt1 is the eigenvalue of larger magnitude, rt2 from the
        // determinant (no cancellation).
        const M pair = (!done) & (m == V::splat(l + 1));
        if (V::any(pair)) {
          const D ta = d[l], tc = d[l + 1], b = V::sqrt(e2[l]);
          const D sm = ta + tc, df = ta - tc;
          const D rt = V::sqrt(df * df + (b + b) * (b + b));
          const M big_a = V::abs(ta) > V::abs(tc);
          const D acmx = V::sel(big_a, ta, tc), acmn = V::sel(big_a, tc, ta);
          const D rt1 = V::sel(sm < zero, half * (sm - rt), half * (sm + rt));
          const D rt2 = (acmx / rt1) * acmn - (b / rt1) * b;
          const M flat = sm == zero;
          d[l] = V::sel(pair, V::sel(flat, half * rt, rt1), d[l]);
          d[l + 1] = V::sel(pair, V::sel(flat, -half * rt, rt2), d[l + 1]);
          e2[l] = V::sel(pair, zero, e2[l]);
          done = done | pair;
        }
      }
      iter = V::sel(done, iter, iter + one);
      done = done | (iter > V::splat(60));
      const M alive = !done;
      if (!V::any(alive)) break;  // every lane has converged for this l
      const int m_top = static_cast<int>(V::max(V::sel(alive, m, V::splat(l))));
      D dm = d[n - 1];
      for (int mm = l + 1; mm < n - 1; ++mm) dm = V::sel(m == V::splat(mm), d[mm], dm);
      // Wilkinson-type shift from the top 2×2.
      const D p0 = d[l];
      const D rte = V::sqrt(e2[l]);
      const D sg = (d[l + 1] - p0) / (two * rte);
      const D r0 = V::sqrt(sg * sg + one);
      const D sigma = p0 - rte / (sg + V::sel(sg >= zero, r0, -r0));
      D c = one, s = zero, gamma = dm - sigma, p = gamma * gamma;
      for (int i = m_top - 1; i >= l; --i) {
        const M run = alive & (V::splat(i) < m);
        const D bb = e2[i];
        const D r = p + bb;
        e2[i + 1] = V::sel(run & (V::splat(i + 1) < m), s * r, e2[i + 1]);
        const D inv_r = one / r;
        const D c2 = p * inv_r, s2 = bb * inv_r;
        const D g2 = c2 * (d[i] - sigma) - s2 * gamma;
        d[i + 1] = V::sel(run, gamma + (d[i] - g2), d[i + 1]);
        const D p2 = V::sel(c2 != zero, (g2 * g2) / c2, c * bb);
        c = V::sel(run, c2, c);
        s = V::sel(run, s2, s);
        gamma = V::sel(run, g2, gamma);
        p = V::sel(run, p2, p);
      }
      e2[l] = V::sel(alive, s * p, e2[l]);
      d[l] = V::sel(alive, sigma + gamma, d[l]);
    }
  }
  // Ascending order: an optimal 12-comparator network for 6 keys.
  constexpr int kNet[12][2] = {{0, 5}, {1, 3}, {2, 4}, {1, 2}, {3, 4}, {0, 3},
                               {2, 5}, {0, 1}, {2, 3}, {4, 5}, {1, 2}, {3, 4}};
  for (const auto& cmp : kNet) {
    const M lt = d[cmp[0]] < d[cmp[1]];
    const D lo = V::sel(lt, d[cmp[0]], d[cmp[1]]);
    const D hi = V::sel(lt, d[cmp[1]], d[cmp[0]]);
    d[cmp[0]] = lo, d[cmp[1]] = hi;
  }
  for (int i = 0; i < n; ++i) ev[i] = d[i];
}

/// det by Gaussian elimination with partial pivoting (row swaps as selects); a overwritten.
template <class V>
typename V::D determinant_lanes(typename V::D (&a)[6][6]) {
  using D = typename V::D;
  using M = typename V::M;
  const D zero = V::splat(0.0), one = V::splat(1.0);
  D det = one;
  M singular = zero != zero;
  for (int c = 0; c < 6; ++c) {
    D p = V::splat(c), best = V::abs(a[c][c]);
    for (int i = c + 1; i < 6; ++i) {
      const M larger = V::abs(a[i][c]) > best;
      p = V::sel(larger, V::splat(i), p);
      best = V::sel(larger, V::abs(a[i][c]), best);
    }
    for (int i = c + 1; i < 6; ++i) {
      const M swap = p == V::splat(i);
      for (int j = c; j < 6; ++j) {
        const D top = a[c][j], other = a[i][j];
        a[c][j] = V::sel(swap, other, top);
        a[i][j] = V::sel(swap, top, other);
      }
    }
    singular = singular | (a[c][c] == zero);
    det = V::sel(p != V::splat(c), -det, det);
    det *= a[c][c];
    const D inv = one / a[c][c];
    for (int i = c + 1; i < 6; ++i) {
      const D fct = a[i][c] * inv;
      for (int j = c + 1; j < 6; ++j) a[i][j] -= fct * a[c][j];
    }
  }
  return V::sel(singular, zero, det);
}

/// Singular values (descending) and det of square L: det from the pivoted LU, σ1..σ5 from the eigenvalues
/// of G = LᵀL, and σ6 = |det L| / (σ1⋯σ5), which keeps a relative accuracy of ε·cond(L) (not ε·cond(L)²).
template <class V>
void singular_values_lanes(const typename V::D (&L)[6][6], typename V::D (&sigma)[6], typename V::D& det) {
  using D = typename V::D;
  D a[6][6];
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) a[i][j] = L[i][j];
  det = determinant_lanes<V>(a);
  D G[6][6], ev[6];
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j <= i; ++j) {
      D acc = L[0][i] * L[0][j];
      for (int r = 1; r < 6; ++r) acc += L[r][i] * L[r][j];
      G[i][j] = acc;
    }
  eigenvalues_lanes<V>(G, ev);
  const D zero = V::splat(0.0);
  for (int i = 0; i < 6; ++i) sigma[i] = V::sqrt(V::sel(ev[5 - i] < zero, zero, ev[5 - i]));
  const D p5 = sigma[0] * sigma[1] * sigma[2] * sigma[3] * sigma[4];
  const D s6 = V::abs(det) / p5;
  const auto use = (p5 > zero) & (V::abs(det) <= V::splat(std::numeric_limits<double>::max()));
  sigma[5] = V::sel(use, V::sel(sigma[4] < s6, sigma[4], s6), sigma[5]);
}

}  // namespace
}  // namespace vsing::detail
