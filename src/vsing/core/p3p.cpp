// P3P: the distance equations in the depths λ_i along m_i = (x_i, y_i, 1), reduced to a quartic R(v) in
// v = λ_3/λ_1 by the resultant of two conics in (u, v), u = λ_2/λ_1; solved in double (fast) or with exact
// rational coefficients, square-free decomposition and Sturm isolation (certified). docs/design.md, "P3P".
#include "vsing/core/p3p.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <array>
#include <sstream>

#include "vsing/core/exact_poly.h"

namespace vsing {

Pose absolute_orientation(const Points3& c_points, const Points3& w_points) {
  const int n = static_cast<int>(c_points.size());
  Vec3 mc = Vec3::Zero(), mw = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    mc += c_points[i];
    mw += w_points[i];
  }
  mc /= n;
  mw /= n;
  Mat3 C = Mat3::Zero();
  for (int i = 0; i < n; ++i) C += (w_points[i] - mw) * (c_points[i] - mc).transpose();
  Eigen::JacobiSVD<Mat3> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 D = Mat3::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) D(2, 2) = -1;
  const Mat3 R = svd.matrixU() * D * svd.matrixV().transpose();
  return Pose(R, mw - R * mc);
}

int P3PResult::positive_count() const {
  int n = 0;
  for (const P3PSolution& s : solutions) n += s.positive;
  return n;
}

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// The eliminant from the Gram matrix g of m_1..m_3 and the squared distances a2 = |P2P3|², b2 = |P1P3|²,
// c2 = |P1P2|². With W(v) = |m_1 − v m_3|², the conics (equal u² coefficients k = b2 g22)
//   E1: k u² + p1 u + P0(v) = 0,  p1 = −2 b2 g12,   P0 = b2 g11 − c2 W(v)
//   E2: k u² + q1 v u + Q0(v) = 0, q1 = −2 b2 g23,  Q0 = b2 g33 v² − a2 W(v)
// have the resultant k·R(v), R = k N² + Dn (p1 Q0 − q1 v P0), N = Q0 − P0, Dn = p1 − q1 v; at a root with
// Dn ≠ 0 the common u is N / Dn.
template <class T>
struct Eliminant {
  T g[3][3];
  T a2, b2, c2, k, p1, q1;
  T P0[3], Q0[3], N[3], Dn[2], R[5];
  void build() {
    P0[0] = b2 * g[0][0] - c2 * g[0][0];
    P0[1] = 2 * c2 * g[0][2];
    P0[2] = -c2 * g[2][2];
    Q0[0] = -a2 * g[0][0];
    Q0[1] = 2 * a2 * g[0][2];
    Q0[2] = (b2 - a2) * g[2][2];
    k = b2 * g[1][1];
    p1 = -2 * b2 * g[0][1];
    q1 = -2 * b2 * g[1][2];
    for (int i = 0; i < 3; ++i) N[i] = Q0[i] - P0[i];
    Dn[0] = p1;
    Dn[1] = -q1;
    T M[4];
    M[0] = p1 * Q0[0];
    M[1] = p1 * Q0[1] - q1 * P0[0];
    M[2] = p1 * Q0[2] - q1 * P0[1];
    M[3] = -q1 * P0[2];
    for (int i = 0; i < 5; ++i) R[i] = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R[i + j] += k * N[i] * N[j];
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 4; ++j) R[i + j] += Dn[i] * M[j];
  }
  // The same sums with every term's absolute value: Rabs[i] bounds the magnitudes that cancel in R[i], so
  // that R[i] computed in T is within about 16 ε Rabs[i] of the exact coefficient.
  void bounds(T Rabs[5]) const {
    using std::abs;
    const T g00 = abs(g[0][0]), g02 = abs(g[0][2]), g22 = abs(g[2][2]);
    const T P0a[3] = {(b2 + c2) * g00, 2 * c2 * g02, c2 * g22};
    const T Q0a[3] = {a2 * g00, 2 * a2 * g02, (b2 + a2) * g22};
    const T p1a = abs(p1), q1a = abs(q1), ka = abs(k);
    T Na[3], Ma[4];
    for (int i = 0; i < 3; ++i) Na[i] = Q0a[i] + P0a[i];
    Ma[0] = p1a * Q0a[0];
    Ma[1] = p1a * Q0a[1] + q1a * P0a[0];
    Ma[2] = p1a * Q0a[2] + q1a * P0a[1];
    Ma[3] = q1a * P0a[2];
    const T Dna[2] = {p1a, q1a};
    for (int i = 0; i < 5; ++i) Rabs[i] = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Rabs[i + j] += ka * Na[i] * Na[j];
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 4; ++j) Rabs[i + j] += Dna[i] * Ma[j];
  }
};

void check_inputs(const Points3& w, const VecX& xy) {
  if (w.size() != 3) throw GeometryError("p3p: expected 3 points, found " + std::to_string(w.size()));
  if (xy.size() != 6) throw GeometryError("p3p: expected 6 image coordinates, found " + std::to_string(xy.size()));
  for (int i = 0; i < 3; ++i) {
    if (!w[static_cast<std::size_t>(i)].allFinite())
      throw GeometryError("p3p: point " + std::to_string(i + 1) + " is not finite");
    if (!std::isfinite(xy[2 * i]) || !std::isfinite(xy[2 * i + 1]))
      throw GeometryError("p3p: image point " + std::to_string(i + 1) +
                          " is not finite (a point at infinity or NaN: a direction with Z = 0 has no normalized "
                          "coordinates)");
  }
  const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (const auto& p : pairs) {
    if (w[static_cast<std::size_t>(p[0])] == w[static_cast<std::size_t>(p[1])])
      throw GeometryError("p3p: points " + std::to_string(p[0] + 1) + " and " + std::to_string(p[1] + 1) +
                          " coincide");
    if (xy[2 * p[0]] == xy[2 * p[1]] && xy[2 * p[0] + 1] == xy[2 * p[1] + 1])
      throw GeometryError("p3p: image points " + std::to_string(p[0] + 1) + " and " + std::to_string(p[1] + 1) +
                          " coincide (the camera is on the line through the two points; not handled)");
  }
  const Vec3 e1 = w[1] - w[0], e2 = w[2] - w[0];
  if (e1.cross(e2).squaredNorm() <= 1e-24 * e1.squaredNorm() * e2.squaredNorm())
    throw GeometryError("p3p: the three points are collinear (sine of their angle below 1e-12): the pose about "
                        "their line is undetermined");
}

template <class T>
void fill(Eliminant<T>& e, const Points3& w, const VecX& xy) {
  T m[3][3];
  for (int i = 0; i < 3; ++i) {
    m[i][0] = T(xy[2 * i]);
    m[i][1] = T(xy[2 * i + 1]);
    m[i][2] = T(1);
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e.g[i][j] = m[i][0] * m[j][0] + m[i][1] * m[j][1] + m[i][2] * m[j][2];
  auto d2 = [&](int i, int j) {
    T s = 0;
    for (int c = 0; c < 3; ++c) {
      const T d = T(w[static_cast<std::size_t>(i)][c]) - T(w[static_cast<std::size_t>(j)][c]);
      s += d * d;
    }
    return s;
  };
  e.a2 = d2(1, 2);
  e.b2 = d2(0, 2);
  e.c2 = d2(0, 1);
  e.build();
}

template <class T>
T horner(const T* c, int n, T x) {
  T r = c[n];
  for (int i = n - 1; i >= 0; --i) r = r * x + c[i];
  return r;
}
template <class T>
T horner_abs(const T* c, int n, T x) {
  T r = std::abs(c[n]);
  const T ax = std::abs(x);
  for (int i = n - 1; i >= 0; --i) r = r * ax + std::abs(c[i]);
  return r;
}

// Real roots of c[0] + ... + c[n] xⁿ (c[n] ≠ 0, n ≤ 4): the intervals between the derivative's roots and
// ±the Cauchy bound, a safeguarded Newton in each sign change; a critical point where |p| is at rounding
// level is a double root (mult 2) and no sign change is taken next to it. `err`, when given, bounds the
// magnitudes cancelling in each coefficient (their rounding is then part of "rounding level").
template <class T>
int real_roots_fp(const T* c, int n, T* out, int* mult, const T* err = nullptr) {
  const T eps = std::numeric_limits<T>::epsilon();
  if (n == 1) {
    out[0] = -c[0] / c[1];
    mult[0] = 1;
    return 1;
  }
  T d[4] = {0, 0, 0, 0};
  for (int i = 1; i <= n; ++i) d[i - 1] = static_cast<T>(i) * c[i];
  T crit[4];
  int cm[4];
  const int nc = real_roots_fp<T>(d, n - 1, crit, cm);
  T bound = 0;
  for (int i = 0; i < n; ++i) bound = std::max(bound, std::abs(c[i] / c[n]));
  bound = 1 + bound;
  T xs[6], fs[6];
  bool tangent[6];
  int m = 0;
  xs[m] = -bound;
  tangent[m] = false;
  fs[m++] = horner<T>(c, n, -bound);
  for (int i = 0; i < nc; ++i) {
    if (!(crit[i] > -bound && crit[i] < bound)) continue;
    xs[m] = crit[i];
    const T f = horner<T>(c, n, crit[i]);
    // At rounding level: the evaluation's error, plus the coefficients' own (err: bounds on what cancels).
    T level = 16 * eps * horner_abs<T>(c, n, crit[i]);
    if (err) level += 16 * eps * horner_abs<T>(err, n, crit[i]);
    tangent[m] = std::abs(f) <= level;
    fs[m] = tangent[m] ? T(0) : f;
    ++m;
  }
  xs[m] = bound;
  tangent[m] = false;
  fs[m++] = horner<T>(c, n, bound);
  int r = 0;
  for (int i = 0; i < m; ++i) {
    if (tangent[i]) {
      if (r > 0 && out[r - 1] == xs[i]) continue;
      out[r] = xs[i];
      mult[r++] = 2;
    }
    if (i + 1 == m) break;
    const T fa = fs[i], fb = fs[i + 1];
    if (fa == 0 || fb == 0 || (fa > 0) == (fb > 0)) continue;
    T a = xs[i], b = xs[i + 1], x = (a + b) / 2;
    const bool a_neg = fa < 0;
    for (int it = 0; it < 100; ++it) {
      const T f = horner<T>(c, n, x);
      if (f == 0) break;
      if ((f < 0) == a_neg) a = x;
      else b = x;
      const T df = horner<T>(d, n - 1, x);
      T xn = df != 0 ? x - f / df : (a + b) / 2;
      if (!(xn > a && xn < b)) xn = (a + b) / 2;
      const T step = std::abs(xn - x);
      x = xn;
      if (step <= 2 * eps * std::abs(x) || b - a <= 2 * eps * std::abs(x)) break;
    }
    out[r] = x;
    mult[r++] = 1;
  }
  return r;
}

// The rigid motion between two congruent triangles from their edge frames (Gram–Schmidt on the first two
// edges): exact for three points, and cheaper than an SVD.
Pose pose_from_triangles(const Points3& c, const Points3& w) {
  auto frame = [](const Points3& p) {
    const Vec3 e1 = (p[1] - p[0]).normalized();
    const Vec3 e3 = e1.cross(p[2] - p[0]).normalized();
    Mat3 F;
    F << e1, e3.cross(e1), e3;
    return F;
  };
  const Mat3 R = frame(w) * frame(c).transpose();
  const Vec3 mc = (c[0] + c[1] + c[2]) / 3, mw = (w[0] + w[1] + w[2]) / 3;
  return Pose(R, mw - R * mc);
}

// Depths from v and u, polished by Newton on the three distance equations (a step is kept only when it
// lowers the residual: at a double root the Jacobian is singular).
template <class E>
P3PSolution make_solution(const E& e, const Points3& w, const VecX& xy, double v, double u) {
  const double W = e.g[0][0] - 2 * e.g[0][2] * v + e.g[2][2] * v * v;
  Vec3 lam;
  lam[0] = std::sqrt(e.b2 / W);
  lam[1] = u * lam[0];
  lam[2] = v * lam[0];
  auto F = [&](const Vec3& l) {
    return Vec3(l[0] * l[0] * e.g[0][0] - 2 * l[0] * l[1] * e.g[0][1] + l[1] * l[1] * e.g[1][1] - e.c2,
                l[0] * l[0] * e.g[0][0] - 2 * l[0] * l[2] * e.g[0][2] + l[2] * l[2] * e.g[2][2] - e.b2,
                l[1] * l[1] * e.g[1][1] - 2 * l[1] * l[2] * e.g[1][2] + l[2] * l[2] * e.g[2][2] - e.a2);
  };
  Vec3 f = F(lam);
  // Newton with backtracking: near a double root the Jacobian is nearly singular and a full step may
  // overshoot; a step is kept only when it lowers the residual.
  const double res_floor = 8 * kEps * std::max({e.a2, e.b2, e.c2});
  for (int it = 0; it < 12 && f.cwiseAbs().maxCoeff() > res_floor; ++it) {
    Mat3 J;
    J << 2 * (lam[0] * e.g[0][0] - lam[1] * e.g[0][1]), 2 * (lam[1] * e.g[1][1] - lam[0] * e.g[0][1]), 0,
        2 * (lam[0] * e.g[0][0] - lam[2] * e.g[0][2]), 0, 2 * (lam[2] * e.g[2][2] - lam[0] * e.g[0][2]), 0,
        2 * (lam[1] * e.g[1][1] - lam[2] * e.g[1][2]), 2 * (lam[2] * e.g[2][2] - lam[1] * e.g[1][2]);
    const Vec3 step = J.partialPivLu().solve(f);
    if (!step.allFinite()) break;
    bool better = false;
    double t = 1;
    for (int h = 0; h < 6 && !better; ++h, t /= 2) {
      const Vec3 next = lam - t * step;
      const Vec3 fn = F(next);
      if (fn.norm() < f.norm()) {
        lam = next;
        f = fn;
        better = true;
      }
    }
    if (!better) break;
  }
  P3PSolution s;
  s.depths = lam;
  s.ratio = lam[2] / lam[0];  // polished (the certified path puts back its certified v)
  Points3 c_pts(3);
  for (int i = 0; i < 3; ++i) c_pts[static_cast<std::size_t>(i)] = lam[i] * Vec3(xy[2 * i], xy[2 * i + 1], 1.0);
  s.w_T_c = pose_from_triangles(c_pts, w);
  const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  double dmax = 0, res = 0;
  for (const auto& p : pairs) {
    const double D = (w[static_cast<std::size_t>(p[0])] - w[static_cast<std::size_t>(p[1])]).norm();
    dmax = std::max(dmax, D);
    res = std::max(res, std::abs((c_pts[static_cast<std::size_t>(p[0])] - c_pts[static_cast<std::size_t>(p[1])]).norm() - D));
  }
  s.residual = res / dmax;
  s.positive = lam[0] > 0 && lam[1] > 0 && lam[2] > 0;
  return s;
}

void sort_by_ratio(std::vector<P3PSolution>& s) {
  std::stable_sort(s.begin(), s.end(), [](const P3PSolution& a, const P3PSolution& b) { return a.ratio < b.ratio; });
}

// The roots of R and their u, in T; false when a root is tangent at T's rounding level (mult 2).
template <class T>
bool fast_roots(const Eliminant<T>& e, std::vector<std::array<double, 3>>& roots) {
  int n = 4;
  while (n > 0 && e.R[n] == 0) --n;
  T v[4], rabs[5];
  int mult[4];
  e.bounds(rabs);
  const int nr = n >= 1 ? real_roots_fp<T>(e.R, n, v, mult, rabs) : 0;
  bool simple = true;
  roots.clear();
  for (int r = 0; r < nr; ++r) {
    const T num = e.N[0] + v[r] * (e.N[1] + v[r] * e.N[2]);
    const T den = e.Dn[0] + v[r] * e.Dn[1];
    roots.push_back({static_cast<double>(v[r]), static_cast<double>(num / den), static_cast<double>(mult[r])});
    if (!(std::abs(den) > T(1e-9) * (std::abs(e.Dn[0]) + std::abs(e.Dn[1] * v[r])))) roots.back()[1] = NAN;
    simple = simple && mult[r] == 1;
  }
  return simple;
}

}  // namespace

P3PResult p3p_fast(const Points3& w_points, const VecX& xy) {
  check_inputs(w_points, xy);
  Eliminant<double> e;
  fill(e, w_points, xy);
  P3PResult out;
  for (int i = 0; i < 5; ++i) out.quartic[i] = e.R[i];
  double scale = 0, rmax = 0, nmax = 0, dmax = std::max(std::abs(e.Dn[0]), std::abs(e.Dn[1]));
  for (double x : e.N) nmax = std::max(nmax, std::abs(x));
  scale = std::abs(e.k) * nmax * nmax + dmax * (std::abs(e.p1) + std::abs(e.q1)) * nmax;
  for (double x : e.R) rmax = std::max(rmax, std::abs(x));
  if (rmax <= 1e-13 * scale) {
    out.degenerate = true;
    return out;
  }
  std::vector<std::array<double, 3>> roots;
  if (!fast_roots(e, roots)) {
    // Two roots too close for double (a camera near the danger cylinder): R again in long double, which
    // separates roots closer by a factor of about 2^(11/2) before calling them one double root.
    Eliminant<long double> el;
    fill(el, w_points, xy);
    // Still a tangent: the floating verdict (one double root, or two close simple ones, or none) is not
    // decidable in floating point; the exact path decides it (a filter: exact only where floats cannot tell).
    if (!fast_roots(el, roots)) return p3p_certified(w_points, xy);
  }
  for (const auto& rt : roots) {
    const double v = rt[0];
    const int mult = static_cast<int>(rt[2]);
    if (!std::isnan(rt[1])) {
      P3PSolution s = make_solution(e, w_points, xy, v, rt[1]);
      s.multiplicity = mult;
      out.solutions.push_back(s);
      continue;
    }
    // Dn(v) ≈ 0: both conics agree; u from E1's quadratic.
    const double P0 = e.P0[0] + v * (e.P0[1] + v * e.P0[2]);
    const double disc = e.p1 * e.p1 - 4 * e.k * P0;
    if (disc < -1e-12 * e.p1 * e.p1) continue;
    const double sq = std::sqrt(std::max(0.0, disc));
    const bool two = sq > 1e-9 * std::abs(e.p1);
    for (int t = 0; t < (two ? 2 : 1); ++t) {
      P3PSolution s = make_solution(e, w_points, xy, v, (-e.p1 + (t ? -sq : sq)) / (2 * e.k));
      s.multiplicity = mult;
      s.shared_ratio = two;
      out.solutions.push_back(s);
    }
  }
  sort_by_ratio(out.solutions);
  return out;
}

P3PResult p3p_certified(const Points3& w_points, const VecX& xy) {
  using namespace exact;
  check_inputs(w_points, xy);
  Eliminant<Q> e;
  fill(e, w_points, xy);
  Eliminant<double> ed;  // the same numbers rounded, for the solutions' polish
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) ed.g[i][j] = e.g[i][j].get_d();
  ed.a2 = e.a2.get_d();
  ed.b2 = e.b2.get_d();
  ed.c2 = e.c2.get_d();
  ed.build();
  P3PResult out;
  out.certified = true;
  Poly R(e.R, e.R + 5);
  trim(R);
  for (int i = 0; i < 5; ++i) out.quartic[i] = e.R[i].get_d();
  if (R.empty()) {
    out.degenerate = true;
    return out;
  }
  const Poly N(e.N, e.N + 3), Dn = lin(e.Dn[0], e.Dn[1]), V = lin(Q(0), Q(1));
  Poly Nt = N;
  trim(Nt);
  R = primitive(R);
  // The Sturm sequence of R ends at gcd(R, R′) (up to a factor): a constant there means R is square-free,
  // the usual case, and its sequence serves; otherwise Yun's decomposition gives the multiplicities.
  const Sturm st_r(R);
  std::vector<std::pair<int, Poly>> factors;
  const bool square_free_r = deg(st_r.seq.back()) == 0;
  if (square_free_r) factors.emplace_back(1, R);
  else factors = square_free(R);
  for (const auto& [mult, fr] : factors) {
    const Poly f = primitive(fr);
    // Floating guesses of f's roots (coefficients scaled by the largest, so that they stay finite).
    Q big = 0;
    for (const Q& c : f) big = std::max(big, Q(abs(c)));
    double fd[5] = {0, 0, 0, 0, 0};
    for (int i = 0; i <= deg(f); ++i) fd[i] = Q(f[static_cast<std::size_t>(i)] / big).get_d();
    double guess[4];
    int gm[4];
    const int ng = real_roots_fp<double>(fd, deg(f), guess, gm);
    const Sturm st_f = square_free_r ? Sturm(Poly{Q(1)}) : Sturm(f);
    const Sturm& st = square_free_r ? st_r : st_f;
    for (RootBox b : real_roots_near(f, st, std::vector<double>(guess, guess + ng))) {
      const double v = b.lo == b.hi ? b.lo.get_d() : 0.5 * (b.lo.get_d() + b.hi.get_d());
      const int sv = sign_at_root(V, f, b);
      const int sd = sign_at_root(Dn, f, b);
      if (sd != 0) {
        const int sn = sign_at_root(Nt, f, b);
        const double num = ed.N[0] + v * (ed.N[1] + v * ed.N[2]);
        const double den = ed.Dn[0] + v * ed.Dn[1];
        P3PSolution s = make_solution(ed, w_points, xy, v, num / den);
        s.multiplicity = mult;
        s.ratio = v;
        s.positive = sv > 0 && sn * sd > 0;
        s.v_lo = b.lo.get_d();
        s.v_hi = b.hi.get_d();
        out.solutions.push_back(s);
        continue;
      }
      // Dn(v) = 0 exactly: v = −Dn0/Dn1 is rational and both conics coincide there; u solves E1 exactly.
      const Q vq = -e.Dn[0] / e.Dn[1];
      const Q P0 = e.P0[0] + vq * (e.P0[1] + vq * e.P0[2]);
      const Q disc = e.p1 * e.p1 - 4 * e.k * P0;
      if (sgn(disc) < 0) continue;
      // Signs of the u roots: product P0/k, sum −p1/k (k > 0).
      const int sprod = sgn(P0), ssum = sgn(-e.p1);
      const double sq = std::sqrt(disc.get_d());
      const int count = sgn(disc) > 0 ? 2 : 1;
      for (int t = 0; t < count; ++t) {
        const double u = (-ed.p1 + (t ? -sq : sq)) / (2 * ed.k);
        P3PSolution s = make_solution(ed, w_points, xy, vq.get_d(), u);
        s.multiplicity = mult;
        s.shared_ratio = count == 2;
        s.ratio = vq.get_d();
        int su;
        if (count == 1) su = ssum;                        // u = −p1 / 2k
        else if (sprod > 0) su = ssum;                    // both of the sum's sign
        else if (sprod < 0) su = t == 0 ? 1 : -1;         // the + root is the positive one
        else su = (t == 0) == (ssum > 0) ? ssum : 0;      // one root 0, the other of the sum's sign
        s.positive = sv > 0 && su > 0;
        s.v_lo = s.v_hi = vq.get_d();
        out.solutions.push_back(s);
      }
    }
  }
  sort_by_ratio(out.solutions);
  return out;
}

std::vector<Pose> p3p_solutions(const Points3& w_points, const VecX& xy) {
  const P3PResult r = p3p_certified(w_points, xy);
  std::vector<Pose> out;
  for (const P3PSolution& s : r.solutions)
    if (s.positive) out.push_back(s.w_T_c);
  const Vec3 centroid = (w_points[0] + w_points[1] + w_points[2]) / 3.0;
  std::stable_sort(out.begin(), out.end(), [&](const Pose& a, const Pose& b) {
    return (a.w_c - centroid).norm() < (b.w_c - centroid).norm();
  });
  return out;
}

}  // namespace vsing
