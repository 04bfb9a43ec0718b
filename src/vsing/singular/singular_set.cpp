// Exact singular set of n object points: triple cylinders as rational quadrics, elimination to one
// univariate polynomial over Q (GMP), Sturm isolation of its real roots, back-substitution in exact interval
// arithmetic over the refined root box (a proven error bound per centre), an independent re-check of every
// centre on every triple cylinder, and σ_min(L) at a look-at pose.
//
// The elimination (n >= 4, base four non-coplanar points, coordinates y = x − O with O their sphere centre):
// every base cylinder is the central quadric yᵀ(N I − w wᵀ)y = N r² (w the triple normal, N = |w|²), linear
// in the six monomials m = (y1², y2², y3², y1y2, y1y3, y2y3). After a random rational change y = T y', the
// four equations give y1², y2², y1y2, y1y3 as affine functions of s = y3² and t = y2y3, and m is of rank
// one (m = y' y'ᵀ) with y3 ≠ 0 iff three conics c1, c2, c3 in (s, t) vanish. Res_t(c1, c2) and the
// back-substitution t = −S0(s)/S1(s) into c3 give g(s) whose roots are, one to one, the solutions m:
// real s > 0 is a real pair ±y', s < 0 an imaginary pair. Every step is exact; a coordinate change that is
// not generic (s = 0 a root, S1 = 0 at a root, a singular block) is detected exactly and another is tried.
#include "vsing/singular/singular_set.h"

#include <gmpxx.h>
#include <time.h>
#include <tbb/parallel_for.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <chrono>
#include <random>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "vsing/core/exact_poly.h"
#include "vsing/core/interaction.h"
#include "vsing/core/pose.h"
#include "vsing/singular/visibility.h"

namespace vsing::singular {

double SingularSet::largest_sigma_min() const {
  double m = 0;
  for (const SingularCentre& c : centres)
    if (std::isfinite(c.sigma_min)) m = std::max(m, c.sigma_min);
  return m;
}

double SingularSet::largest_sigma_ratio() const {
  double m = 0;
  for (const SingularCentre& c : centres)
    if (std::isfinite(c.sigma_ratio)) m = std::max(m, c.sigma_ratio);
  return m;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Polynomials over Q, Sturm isolation, signs at roots: vsing/core/exact_poly.h.
using namespace ::vsing::exact;
using QVec = std::array<Q, 3>;
using QMat = std::array<std::array<Q, 3>, 3>;

// ---------------------------------------------------------------- exact vectors and quadrics
QVec qv(const Vec3& p) { return {Q(p.x()), Q(p.y()), Q(p.z())}; }
QVec sub(const QVec& a, const QVec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
QVec addv(const QVec& a, const QVec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
QVec mulv(const QVec& a, const Q& k) { return {a[0] * k, a[1] * k, a[2] * k}; }
Q dot(const QVec& a, const QVec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
QVec cross(const QVec& a, const QVec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Q det3(const QVec& a, const QVec& b, const QVec& c) { return dot(a, cross(b, c)); }
Vec3 to_d(const QVec& a) { return {a[0].get_d(), a[1].get_d(), a[2].get_d()}; }

/// Quadric yᵀQy + 2bᵀy + c = 0 (the triple cylinder scaled by N = |w|², in coordinates y = x − origin).
struct Quadric {
  QMat A;
  QVec b;
  Q c;
};

/// Circumcentre of the triangle a, b, c (precondition: not collinear).
QVec circumcentre(const QVec& a, const QVec& b, const QVec& c) {
  const QVec u = sub(b, a), v = sub(c, a), w = cross(u, v);
  const QVec num = addv(mulv(cross(v, w), dot(u, u)), mulv(cross(w, u), dot(v, v)));
  return addv(a, mulv(num, Q(1) / (2 * dot(w, w))));
}

Quadric cylinder_quadric(const QVec& a, const QVec& b, const QVec& c, const QVec& origin) {
  const QVec w = cross(sub(b, a), sub(c, a));
  const Q N = dot(w, w);
  const QVec cc = circumcentre(a, b, c);
  const QVec d = sub(cc, origin);
  const Q r2 = dot(sub(a, cc), sub(a, cc));
  Quadric q;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) q.A[i][j] = (i == j ? N : Q(0)) - w[i] * w[j];
  QVec Qd;
  for (int i = 0; i < 3; ++i) Qd[i] = q.A[i][0] * d[0] + q.A[i][1] * d[1] + q.A[i][2] * d[2];
  q.b = mulv(Qd, Q(-1));
  q.c = dot(d, Qd) - N * r2;
  return q;
}

Quadric transformed(const Quadric& q, const QMat& T) {  // y = T y'
  Quadric r;
  QMat QT;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) QT[i][j] = q.A[i][0] * T[0][j] + q.A[i][1] * T[1][j] + q.A[i][2] * T[2][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.A[i][j] = T[0][i] * QT[0][j] + T[1][i] * QT[1][j] + T[2][i] * QT[2][j];
  for (int j = 0; j < 3; ++j) r.b[j] = T[0][j] * q.b[0] + T[1][j] * q.b[1] + T[2][j] * q.b[2];
  r.c = q.c;
  return r;
}

/// Monomial coefficients (y1², y2², y3², y1y2, y1y3, y2y3) of yᵀQy.
std::array<Q, 6> monomial_row(const QMat& Qm) {
  return {Qm[0][0], Qm[1][1], Qm[2][2], 2 * Qm[0][1], 2 * Qm[0][2], 2 * Qm[1][2]};
}

/// An affine form c0 + cs·s + ct·t.
struct Aff {
  Q c0, cs, ct;
};
/// An affine form multiplied by S1 after t = −S0/S1: a polynomial in s.
Poly times_s1(const Aff& a, const Poly& S0, const Poly& S1) {
  return psub(pmul(lin(a.c0, a.cs), S1), pscale(S0, a.ct));
}
using PolyT = std::array<Poly, 3>;  // coefficients of t⁰, t¹, t² (polynomials in s)

// Deterministic generic coordinate changes: small integer matrices from a fixed LCG.
QMat coordinate_change(int k) {
  if (k == 0) return {{{Q(1), Q(0), Q(0)}, {Q(0), Q(1), Q(0)}, {Q(0), Q(0), Q(1)}}};
  std::uint64_t st = 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(k) + 12345u;
  for (;;) {
    QMat T;
    for (auto& row : T)
      for (Q& e : row) {
        st = st * 6364136223846793005ull + 1442695040888963407ull;
        e = Q(static_cast<long>((st >> 33) % 19) - 9);
      }
    if (sgn(det3({T[0][0], T[1][0], T[2][0]}, {T[0][1], T[1][1], T[2][1]}, {T[0][2], T[1][2], T[2][2]})) != 0)
      return T;
  }
}

/// Exact 4×4 solve B X = R (R with several columns); false when B is singular.
bool solve4(std::array<std::array<Q, 4>, 4> B, std::vector<std::array<Q, 4>>& R) {
  for (int c = 0; c < 4; ++c) {
    int piv = -1;
    for (int r = c; r < 4; ++r)
      if (sgn(B[r][c]) != 0) {
        piv = r;
        break;
      }
    if (piv < 0) return false;
    std::swap(B[c], B[piv]);
    for (auto& col : R) std::swap(col[c], col[piv]);
    for (int r = 0; r < 4; ++r) {
      if (r == c || sgn(B[r][c]) == 0) continue;
      const Q f = B[r][c] / B[c][c];
      for (int k = c; k < 4; ++k) B[r][k] -= f * B[c][k];
      for (auto& col : R) col[r] -= f * col[c];
    }
  }
  for (int r = 0; r < 4; ++r)
    for (auto& col : R) col[r] /= B[r][r];
  return true;
}

int exact_rank(std::vector<std::vector<Q>> A) {
  int rank = 0;
  const int rows = static_cast<int>(A.size()), cols = rows ? static_cast<int>(A[0].size()) : 0;
  for (int c = 0; c < cols && rank < rows; ++c) {
    int piv = -1;
    for (int r = rank; r < rows; ++r)
      if (sgn(A[r][c]) != 0) {
        piv = r;
        break;
      }
    if (piv < 0) continue;
    std::swap(A[rank], A[piv]);
    for (int r = 0; r < rows; ++r) {
      if (r == rank || sgn(A[r][c]) == 0) continue;
      const Q f = A[r][c] / A[rank][c];
      for (int k = c; k < cols; ++k) A[r][k] -= f * A[rank][k];
    }
    ++rank;
  }
  return rank;
}

// ---------------------------------------------------------------- the elimination for four points
struct Elimination {
  bool ok = false;
  std::string why;  // when !ok
  QMat T;
  Aff X, Y, XY, XZ;  // y1², y2², y1y2, y1y3 in terms of s = y3², t = y2y3
  Poly S0, S1;       // t = −S0/S1 on the solutions
  Poly g;            // eliminant: its roots are the solutions m, one to one
  Poly gsf;          // its square-free part
  std::vector<RootBox> roots;  // real roots of gsf, ascending, none at 0
};

Elimination eliminate(const std::array<Quadric, 4>& base, std::vector<std::string>& warnings, int& tries) {
  Elimination e;
  // Rank of the monomial system and its consistency (coordinate-free), computed only when a block is singular:
  // with rank 4 and a consistent system some coordinate change makes the (y1², y2², y1y2, y1y3) block regular.
  auto rank_failure = [&]() -> std::optional<Elimination> {
    std::vector<std::vector<Q>> A, Ab;
    for (const Quadric& q : base) {
      const auto row = monomial_row(q.A);
      A.emplace_back(row.begin(), row.end());
      Ab.emplace_back(row.begin(), row.end());
      Ab.back().push_back(-q.c);
    }
    const int ra = exact_rank(A), rab = exact_rank(Ab);
    Elimination f;
    if (ra < rab) {
      f.ok = true;  // inconsistent linear system in m: no centre at all, real or complex
      f.g = Poly{Q(1)};
      f.gsf = f.g;
      f.why = "the four cylinder equations are inconsistent as linear equations in the monomials";
      return f;
    }
    if (ra < 4) {
      f.why = "the four cylinder quadrics are linearly dependent (rank " + std::to_string(ra) +
              " < 4): the intersection may be a curve";
      return f;
    }
    return std::nullopt;
  };
  bool rank_checked = false;
  for (int k = 0; k < 12; ++k) {
    tries = k + 1;
    const QMat T = coordinate_change(k);
    std::array<std::array<Q, 4>, 4> B;
    std::vector<std::array<Q, 4>> R(3);  // columns: constant, coefficient of s, coefficient of t
    for (int i = 0; i < 4; ++i) {
      const Quadric q = transformed(base[static_cast<std::size_t>(i)], T);
      const auto row = monomial_row(q.A);
      B[i] = {row[0], row[1], row[3], row[4]};
      R[0][i] = -q.c;
      R[1][i] = -row[2];
      R[2][i] = -row[5];
    }
    if (!solve4(B, R)) {
      if (!rank_checked) {
        rank_checked = true;
        if (auto f = rank_failure()) return *f;
      }
      warnings.push_back("coordinate change " + std::to_string(k) + " not generic (singular monomial block)");
      continue;
    }
    const Aff X{R[0][0], R[1][0], R[2][0]}, Y{R[0][1], R[1][1], R[2][1]}, XY{R[0][2], R[1][2], R[2][2]},
        XZ{R[0][3], R[1][3], R[2][3]};
    const Poly s{Q(0), Q(1)};
    const Poly alpha = lin(XZ.c0, XZ.cs);
    // c1 = t² − Y s, c2 = XZ² − X s, c3 = XY s − XZ t
    const PolyT c1{psub(Poly{}, pmul(lin(Y.c0, Y.cs), s)), pscale(s, -Y.ct), Poly{Q(1)}};
    const PolyT c2{psub(pmul(alpha, alpha), pmul(lin(X.c0, X.cs), s)),
                   psub(pscale(alpha, 2 * XZ.ct), pscale(s, X.ct)), [&] {
                     Poly p{XZ.ct * XZ.ct};
                     trim(p);
                     return p;
                   }()};
    const PolyT c3{pmul(lin(XY.c0, XY.cs), s), psub(pscale(s, XY.ct), alpha), [&] {
                     Poly p{-XZ.ct};
                     trim(p);
                     return p;
                   }()};
    const Poly& f0 = c1[0];
    const Poly& f1 = c1[1];
    const Poly& f2 = c1[2];
    const Poly& g0 = c2[0];
    const Poly& g1 = c2[1];
    const Poly& g2 = c2[2];
    const Poly A0 = psub(pmul(f2, g0), pmul(g2, f0));
    const Poly R12 = psub(pmul(A0, A0), pmul(psub(pmul(f2, g1), pmul(g2, f1)), psub(pmul(f1, g0), pmul(g1, f0))));
    const Poly S1 = psub(pmul(g2, f1), pmul(f2, g1));
    const Poly S0 = psub(pmul(g2, f0), pmul(f2, g0));
    if (R12.empty()) {
      warnings.push_back("coordinate change " + std::to_string(k) + " not generic (c1, c2 share a factor)");
      continue;
    }
    const Poly H = padd(psub(pmul(c3[2], pmul(S0, S0)), pmul(c3[1], pmul(S0, S1))), pmul(c3[0], pmul(S1, S1)));
    const Poly g = H.empty() ? monic(R12) : pgcd(R12, H);
    if (psign(g, Q(0)) == 0) {
      warnings.push_back("coordinate change " + std::to_string(k) + " not generic (a root at y3 = 0)");
      continue;
    }
    if (deg(pgcd(g, S1)) >= 1) {
      warnings.push_back("coordinate change " + std::to_string(k) + " not generic (S1 vanishes at a root)");
      continue;
    }
    e.ok = true;
    e.T = T;
    e.X = X;
    e.Y = Y;
    e.XY = XY;
    e.XZ = XZ;
    e.S0 = S0;
    e.S1 = S1;
    e.g = g;
    e.gsf = deg(g) >= 1 ? pdiv(g, pgcd(g, deriv(g))) : g;
    if (deg(e.gsf) >= 1) {
      const Sturm st(e.gsf);
      const Q bound = cauchy_bound(e.gsf);
      const int vlo = st.changes(-bound), v0 = st.changes(Q(0)), vhi = st.changes(bound);
      isolate(e.gsf, st, -bound, Q(0), vlo, v0, e.roots);
      isolate(e.gsf, st, Q(0), bound, v0, vhi, e.roots);
    }
    return e;
  }
  e.why = "no generic coordinate change among 12 tried";
  return e;
}

// ---------------------------------------------------------------- floating-point checks
struct TripleCyl {
  Vec3 c, a;
  double r;
};

std::vector<TripleCyl> all_cylinders(const Points3& p) {
  std::vector<TripleCyl> out;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const TriangleGeometry g = triangle_geometry(p[i], p[j], p[k], 0.0);
        out.push_back({g.circumcenter, g.normal, g.circumradius});
      }
  return out;
}


// ---------------------------------------------------------------- proven centre positions
// A centre is x = O ± T y'(s) with y' = (XZ(s, t)/√s, t/√s, √s), t = −S0(s)/S1(s), s the root isolated by an exact
// box. Exact rational interval arithmetic over the (refined) box encloses every coordinate of the exact centre;
// the reported double position is the enclosure's midpoint and error_bound the proven distance to the exact one.
struct QI {  // a closed rational interval [lo, hi]
  Q lo, hi;
};
QI qi(const Q& a) { return {a, a}; }
QI qadd(const QI& a, const QI& b) { return {a.lo + b.lo, a.hi + b.hi}; }
QI qneg(const QI& a) { return {-a.hi, -a.lo}; }
QI qmul(const QI& a, const QI& b) {
  const std::array<Q, 4> p = {Q(a.lo * b.lo), Q(a.lo * b.hi), Q(a.hi * b.lo), Q(a.hi * b.hi)};
  return {*std::min_element(p.begin(), p.end()), *std::max_element(p.begin(), p.end())};
}
QI qscale(const QI& a, const Q& k) { return sgn(k) >= 0 ? QI{a.lo * k, a.hi * k} : QI{a.hi * k, a.lo * k}; }
QI qinv(const QI& a) { return {Q(1) / a.hi, Q(1) / a.lo}; }  // precondition: 0 ∉ a
bool contains_zero(const QI& a) { return sgn(a.lo) <= 0 && sgn(a.hi) >= 0; }
QI peval_i(const Poly& p, const QI& x) {  // Horner: encloses p over x
  QI r = qi(Q(0));
  for (std::size_t i = p.size(); i-- > 0;) r = qadd(qmul(r, x), qi(p[i]));
  return r;
}

// A rational lower (upper) bound of √a, a ≥ 0, within a relative 2^−bits: an mpf square root, then proved by squaring.
Q sqrt_bound(const Q& a, int bits, bool upper) {
  if (sgn(a) == 0) return Q(0);
  const mp_bitcnt_t prec = static_cast<mp_bitcnt_t>(bits + 64);
  const mpf_class fa(a, prec);
  const mpf_class f(sqrt(fa), prec);
  Q q;
  mpq_set_f(q.get_mpq_t(), f.get_mpf_t());
  mpz_class den = 1;
  den <<= static_cast<mp_bitcnt_t>(bits);
  const Q eps(mpz_class(1), den);
  const Q step = upper ? Q(1 + eps) : Q(1 - eps);
  q *= step;
  for (int it = 0; it < 64 && (upper ? q * q < a : q * q > a); ++it) q *= step;  // exact check
  if (upper ? q * q < a : q * q > a) throw std::logic_error("singular_set: square-root bound not proved");
  return q;
}

// Bisect the box of the (simple) root of p until hi − lo <= 2^−bits · hi (exact signs; an exact root ends it).
void refine_box(const Poly& p, RootBox& b, int bits) {
  if (b.lo == b.hi) return;
  const int slo = psign(p, b.lo);
  mpz_class den = 1;
  den <<= static_cast<mp_bitcnt_t>(bits);
  for (int it = 0; it < 20000; ++it) {
    const Q w = b.hi - b.lo;
    if (w <= abs(b.hi) / den && sgn(b.lo) > 0) return;
    const Q m = (b.lo + b.hi) / 2;
    const int sm = psign(p, m);
    if (sm == 0) {
      b.lo = b.hi = m;
      return;
    }
    if (sm == slo) {
      b.lo = m;
    } else {
      b.hi = m;
    }
  }
}

struct Enclosure {
  Vec3 position = Vec3::Zero();
  double bound = std::numeric_limits<double>::infinity();
  bool ok = false;
  std::string why;
};

Enclosure enclose_once(const Elimination& el, const RootBox& rb, int sign, const QVec& O, int bits, bool& done) {
  Enclosure e;
  done = false;
  if (sgn(rb.lo) <= 0) return e;  // the box still reaches s <= 0: refine more
  const QI s{rb.lo, rb.hi};
  const QI s1 = peval_i(el.S1, s);
  if (contains_zero(s1)) return e;  // S1 ≠ 0 at the root (proved in eliminate()): refine more
  const QI t = qneg(qmul(peval_i(el.S0, s), qinv(s1)));
  const QI xz = qadd(qadd(qi(el.XZ.c0), qscale(s, el.XZ.cs)), qscale(t, el.XZ.ct));
  const QI r{sqrt_bound(rb.lo, bits, false), sqrt_bound(rb.hi, bits, true)};
  const QI ir = qinv(r);
  const std::array<QI, 3> yp = {qmul(xz, ir), qmul(t, ir), r};
  double sum = 0;
  for (int i = 0; i < 3; ++i) {
    QI y = qadd(qadd(qscale(yp[0], el.T[i][0]), qscale(yp[1], el.T[i][1])), qscale(yp[2], el.T[i][2]));
    if (sign < 0) y = qneg(y);
    const QI x = qadd(qi(O[static_cast<std::size_t>(i)]), y);
    const Q mid = (x.lo + x.hi) / 2;
    const double d = mid.get_d();
    e.position[i] = d;
    const Q dd(d);
    const Q dev = std::max(Q(dd - x.lo), Q(x.hi - dd));
    const double dv = dev.get_d();
    sum += dv * dv;
  }
  e.bound = std::sqrt(sum) * (1 + 1e-12);  // get_d and sqrt round: inflate past their error
  done = true;
  return e;
}

// The centre of branch `sign` at the root in rb, with a proven error bound: refine until the bound is at the
// double rounding of the position (or tiny next to the tolerance); ok iff bound <= tol · (scale + |x − O|) plus
// the double rounding of x.
Enclosure certified_centre(const Elimination& el, RootBox rb, int sign, const QVec& O, double scale, double tol,
                           int max_bits) {
  Enclosure best;
  int bits = std::min(64, max_bits);
  for (; bits <= max_bits; bits *= 2) {
    refine_box(el.gsf, rb, bits);
    bool done = false;
    const Enclosure e = enclose_once(el, rb, sign, O, bits, done);
    if (!done) continue;
    best = e;
    const double floor = std::max(1e-6 * tol * scale, 1e-15 * (e.position.norm() + scale));
    if (e.bound <= floor || rb.lo == rb.hi) break;
  }
  if (!std::isfinite(best.bound)) {
    best.position = to_d(O);
    best.why = "no enclosure of the centre with its root refined to " + std::to_string(max_bits) +
               " bits (S1 or s not yet separated from 0)";
    return best;
  }
  // Relative to the object (longest edge) and to the centre's distance from O (a far centre cannot be stated
  // finer than its own size), plus the double rounding of the position itself.
  const Vec3 Od = to_d(O);
  const double allowed = tol * (scale + (best.position - Od).norm()) + 4e-16 * best.position.norm();
  best.ok = best.bound <= allowed;
  if (!best.ok) {
    std::ostringstream os;
    os.precision(3);
    os << "the centre near (" << best.position.x() << ", " << best.position.y() << ", " << best.position.z()
       << ") is proved only within " << best.bound << " (more than " << allowed << " = " << tol
       << " x (longest edge + its distance from the sphere centre)) after refining its root to "
       << std::min(bits, max_bits) << " bits";
    best.why = os.str();
  }
  return best;
}

/// An exactly represented triple cylinder: ρ²(x) = |x − cc|² − (w·(x − cc))²/N, radius² r2.
struct ExactCyl {
  QVec w, cc;
  Q N, r2;
  bool exact = false;  // false: checked in double only (n > kExactCheckPoints, not a base cylinder)
};
constexpr std::size_t kExactCheckPoints = 19;  // up to C(19, 3) = 969 cylinders checked exactly per centre

std::vector<ExactCyl> exact_cylinders(const std::vector<QVec>& P, const std::array<std::size_t, 4>& base) {
  std::vector<ExactCyl> out;
  const std::size_t n = P.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        ExactCyl c;
        const int in_base = static_cast<int>(std::count(base.begin(), base.end(), i) +
                                             std::count(base.begin(), base.end(), j) +
                                             std::count(base.begin(), base.end(), k));
        c.exact = n <= kExactCheckPoints || in_base == 3;
        if (c.exact) {
          c.w = cross(sub(P[j], P[i]), sub(P[k], P[i]));
          c.N = dot(c.w, c.w);
          c.cc = circumcentre(P[i], P[j], P[k]);
          c.r2 = dot(sub(P[i], c.cc), sub(P[i], c.cc));
        }
        out.push_back(std::move(c));
      }
  return out;
}

// Independent re-check of a reported centre on every triple cylinder: its distance |ρ − r| to each cylinder is
// at most |x − exact centre| <= bound (the exact centre lies on all of them). Exact distances (rational ρ² − r²)
// on the cylinders marked exact, double ones with a rounding slack on the others. Returns the largest distance;
// sets `why` (if empty) on the first violation.
double verify_on_cylinders(const std::vector<ExactCyl>& ex, const std::vector<TripleCyl>& cyl, const Vec3& x,
                           double bound, const std::string& where, std::string& why) {
  const QVec X = qv(x);
  double worst = 0;
  for (std::size_t k = 0; k < ex.size(); ++k) {
    double res = 0, allowed = bound * (1 + 1e-9);
    if (ex[k].exact) {
      const QVec d = sub(X, ex[k].cc);
      const Q wd = dot(ex[k].w, d);
      const Q rho2 = dot(d, d) - wd * wd / ex[k].N;
      const Q f = rho2 - ex[k].r2;
      res = std::abs(f.get_d()) / (std::sqrt(std::max(0.0, rho2.get_d())) + std::sqrt(ex[k].r2.get_d()));
    } else {
      const Vec3 d = x - cyl[k].c;
      res = std::abs((d - cyl[k].a * cyl[k].a.dot(d)).norm() - cyl[k].r);
      allowed += 1e-8 * (d.norm() + cyl[k].r);
    }
    worst = std::max(worst, res);
    if (!(res <= allowed) && why.empty()) {
      std::ostringstream os;
      os.precision(3);
      os << where << " is " << res << " from triple cylinder " << k + 1 << " (" << (ex[k].exact ? "exact" : "double")
         << " distance), more than its proven error bound " << bound;
      why = os.str();
    }
  }
  return worst;
}

Vec3 centroid(const Points3& p) {
  Vec3 m = Vec3::Zero();
  for (const Vec3& q : p) m += q;
  return m / static_cast<double>(p.size());
}

double scale_of(const Points3& p) {
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) s = std::max(s, (p[i] - p[j]).norm());
  return s;
}

}  // namespace


std::pair<double, double> look_at_sigma(const Points3& pts, const Vec3& w_c) {
  const double scale = scale_of(pts);
  Vec3 target = centroid(pts);
  if ((target - w_c).norm() < 1e-9 * scale) target = w_c + Vec3::UnitZ();
  const Pose w_T_c = look_at(w_c, target);
  MatX6 L(2 * static_cast<Eigen::Index>(pts.size()), 6);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec3 c_p = w_T_c.to_camera(pts[i]);
    if (std::abs(c_p.z()) < 1e-9 * scale) return {kNaN, kNaN};
    L.middleRows<2>(2 * static_cast<Eigen::Index>(i)) = interaction_point(c_p.x() / c_p.z(), c_p.y() / c_p.z(), c_p.z());
  }
  const Eigen::JacobiSVD<MatX6> svd(L);
  const auto& s = svd.singularValues();
  return {s[5], s[0] > 0 ? s[5] / s[0] : kNaN};
}

namespace {

// Some direction sees every point strictly in front iff w_c ∉ conv(points) (a strictly separating plane).
// Carathéodory: a point of the hull of a non-coplanar set lies in one of its non-degenerate tetrahedra.
bool admissible(const Points3& p, const Vec3& w_c) {
  const double scale = scale_of(p);
  for (const Vec3& q : p)
    if ((q - w_c).norm() <= 1e-12 * scale) return false;
  const std::size_t n = p.size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c)
        for (std::size_t d = c + 1; d < n; ++d) {
          Mat3 M;
          M << p[b] - p[a], p[c] - p[a], p[d] - p[a];
          if (std::abs(M.determinant()) <= 1e-12 * scale * scale * scale) continue;
          const Vec3 l = M.partialPivLu().solve(w_c - p[a]);
          if (l.minCoeff() >= -1e-12 && l.sum() <= 1 + 1e-12) return false;
        }
  return true;
}

std::string idx_list(std::initializer_list<std::size_t> l) {
  std::string s;
  for (std::size_t i : l) s += (s.empty() ? "" : ", ") + std::to_string(i + 1);
  return s;
}


}  // namespace

void check_singular_input(const Points3& p, double tol) {
  const double L = scale_of(p);
  if (!(L > 0)) throw GeometryError("all object points coincide");
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if ((p[i] - p[j]).norm() <= tol * L) {
        std::ostringstream os;
        os << "points " << idx_list({i, j}) << " coincide (distance " << (p[i] - p[j]).norm()
           << " <= " << tol << " x the longest edge)";
        throw GeometryError(os.str());
      }
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      for (std::size_t k = j + 1; k < p.size(); ++k) {
        const QVec a = qv(p[i]), b = qv(p[j]), c = qv(p[k]);
        const QVec w = cross(sub(b, a), sub(c, a));
        const double e = std::max({(p[j] - p[i]).norm(), (p[k] - p[i]).norm(), (p[k] - p[j]).norm()});
        const double rel = std::sqrt(dot(w, w).get_d()) / (e * e);
        if (sgn(dot(w, w)) == 0 || rel <= tol) {
          std::ostringstream os;
          os << "points " << idx_list({i, j, k}) << " are collinear (2 x area / longest edge^2 = " << rel
             << "): their 6 x 6 block of L is singular at every pose, the cylinder argument does not apply";
          throw GeometryError(os.str());
        }
      }
}

SingularSet singular_set(const Points3& pts, const SingularSetOptions& opt) {
  SingularSet out;
  out.n_points = pts.size();
  if (pts.size() < 3) throw GeometryError("need at least three object points, got " + std::to_string(pts.size()));
  for (const Vec3& p : pts)
    if (!p.allFinite()) throw GeometryError("an object point is not finite");
  check_singular_input(pts, opt.degenerate_tol);
  if (pts.size() == 3) {
    out.locus = SingularLocus::of_cylinder(singularity_cylinder(pts));
    out.certified = true;
    out.certificate = "certified: three points, the analytic cylinder (closed form)";
    return out;
  }
  const std::size_t n = pts.size();
  const double L = scale_of(pts);
  std::vector<QVec> P;
  for (const Vec3& p : pts) P.push_back(qv(p));

  // Base four: the largest |volume| (ties by index), exactly non-coplanar.
  std::array<std::size_t, 4> base{};
  double best = -1;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c)
        for (std::size_t d = c + 1; d < n; ++d) {
          const double v = std::abs((pts[b] - pts[a]).dot((pts[c] - pts[a]).cross(pts[d] - pts[a])));
          if (v > best && sgn(det3(sub(P[b], P[a]), sub(P[c], P[a]), sub(P[d], P[a]))) != 0) {
            best = v;
            base = {a, b, c, d};
          }
        }
  if (best < 0) {
    // Every point in one plane: all cylinders are perpendicular to it, over the circumcircles.
    out.degeneracy = "coplanar";
    const QVec cc = circumcentre(P[0], P[1], P[2]);
    const Q r2 = dot(sub(P[0], cc), sub(P[0], cc));
    std::size_t off = n;
    for (std::size_t i = 3; i < n && off == n; ++i)
      if (dot(sub(P[i], cc), sub(P[i], cc)) != r2) off = i;
    if (off < n) {
      // Circles 123 and 12i meet only at points 1 and 2, which are off the circles 13i resp. 23i (else the four
      // would be concyclic): no point is on every circle, so no camera centre is on every cylinder.
      out.certified = true;
      out.certificate = "certified: coplanar, points 1, 2, 3, " + std::to_string(off + 1) +
                        " not concyclic (exact test): their four circumcircles share no point, so the cylinders "
                        "have no common point";
      return out;
    }
    out.degeneracy = "concyclic";
    // All cylinders coincide; the stacked L must be checked on that cylinder.
    const Cylinder cyl = singularity_cylinder(Points3{pts[0], pts[1], pts[2]});
    const Vec3 u = (std::abs(cyl.axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(cyl.axis).normalized();
    const Vec3 v = cyl.axis.cross(u);
    const int K = std::max(16, opt.concyclic_samples);
    const int nh = std::max(4, static_cast<int>(std::sqrt(static_cast<double>(K) / 4)));
    const int nt = std::max(4, K / nh);
    double min_ratio = std::numeric_limits<double>::infinity();
    Vec3 argmin = Vec3::Zero();
    int used = 0;
    for (int ih = 0; ih < nh; ++ih) {
      const double h = cyl.radius * (-3.0 + 6.0 * (ih + 0.5) / nh);  // never 0: heights off the plane
      for (int it = 0; it < nt; ++it) {
        const double th = 2 * M_PI * (it + 0.5) / nt;
        const Vec3 x = cyl.center + cyl.radius * (std::cos(th) * u + std::sin(th) * v) + h * cyl.axis;
        const double r = look_at_sigma(pts, x).second;
        if (!std::isfinite(r)) continue;
        ++used;
        if (r < min_ratio) {
          min_ratio = r;
          argmin = x;
        }
      }
    }
    std::ostringstream os;
    os << "not certified: coplanar and concyclic, every triple cylinder is the same cylinder; the stacked L was "
          "checked on "
       << used << " samples of it (heights within +-3 radii): min sigma_min/sigma_max = " << min_ratio << " at ("
       << argmin.x() << ", " << argmin.y() << ", " << argmin.z() << ")";
    out.certificate = os.str();
    if (min_ratio < 1e-8) out.warnings.push_back("a sample of the common cylinder is nearly singular");
    return out;
  }

  out.base = {static_cast<int>(base[0]), static_cast<int>(base[1]), static_cast<int>(base[2]), static_cast<int>(base[3])};
  const QVec &A = P[base[0]], &B = P[base[1]], &C = P[base[2]], &D = P[base[3]];
  const double rel_vol = best / (L * L * L);
  if (rel_vol <= opt.degenerate_tol) {
    std::ostringstream os;
    os << "near-coplanar: the base four's 6 x volume / longest edge^3 = " << rel_vol
       << " (the centres are ill-conditioned in the input)";
    out.warnings.push_back(os.str());
    out.degeneracy = "near-coplanar";
  }
  // Sphere centre O: 2(Pi − A)·O = |Pi|² − |A|².
  const QVec u1 = sub(B, A), u2 = sub(C, A), u3 = sub(D, A);
  const Q rhs1 = dot(B, B) - dot(A, A), rhs2 = dot(C, C) - dot(A, A), rhs3 = dot(D, D) - dot(A, A);
  const Q det = 2 * det3(u1, u2, u3);
  // Cramer with rows u_i: O = (rhs1 (u2×u3) + rhs2 (u3×u1) + rhs3 (u1×u2)) / (2 det[u1,u2,u3]).
  const QVec O = mulv(addv(addv(mulv(cross(u2, u3), rhs1), mulv(cross(u3, u1), rhs2)), mulv(cross(u1, u2), rhs3)),
                      Q(1) / det);
  out.sphere_centre = to_d(O);

  std::array<Quadric, 4> bq = {cylinder_quadric(A, B, C, O), cylinder_quadric(A, B, D, O),
                               cylinder_quadric(A, C, D, O), cylinder_quadric(B, C, D, O)};
  for (const Quadric& q : bq)
    if (sgn(q.b[0]) || sgn(q.b[1]) || sgn(q.b[2]))
      throw std::logic_error("singular_set: a base cylinder axis misses the sphere centre (exact check failed)");

  const Elimination el = eliminate(bq, out.warnings, out.projection_tries);
  if (!el.ok) {
    out.certificate = "not certified: " + el.why;
    return out;
  }
  out.eliminant_degree = deg(el.g);
  if (deg(el.g) < 1) {
    out.certified = true;
    out.certificate = el.why.empty() ? "certified: the eliminant is constant: no centre, real or complex"
                                     : "certified: " + el.why + ": no centre";
    return out;
  }
  std::vector<RootBox> roots = el.roots;
  for (const RootBox& r : roots) (sgn(r.lo) >= 0 ? out.real_pairs : out.complex_pairs)++;
  const int distinct = deg(el.gsf);
  out.complex_pairs += distinct - static_cast<int>(roots.size());

  // The other triple cylinders (n >= 5) in the same coordinates y' (y = x − O = T y').
  struct Other {
    Quadric q;
    std::string name;
  };
  std::vector<Other> others;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const int in_base = static_cast<int>(std::count(base.begin(), base.end(), i) +
                                             std::count(base.begin(), base.end(), j) +
                                             std::count(base.begin(), base.end(), k));
        if (in_base == 3) continue;
        others.push_back({transformed(cylinder_quadric(P[i], P[j], P[k], O), el.T), idx_list({i, j, k})});
      }

  const std::vector<TripleCyl> cyl = all_cylinders(pts);
  const std::vector<ExactCyl> exact_cyl = exact_cylinders(P, base);
  std::ostringstream cert;
  cert << "certified: base points " << idx_list({base[0], base[1], base[2], base[3]}) << ", eliminant of degree "
       << deg(el.g) << " (" << distinct << " distinct roots, Sturm: " << roots.size() << " real, "
       << out.real_pairs << " with a real centre pair)";
  if (distinct < deg(el.g)) cert << ", multiple roots: tangential intersection";
  int excluded_pairs = 0, kept_single = 0;
  std::vector<std::string> failures;  // centres whose position could not be proved (not certified)
  for (RootBox rb : roots) {
    if (sgn(rb.lo) < 0) continue;  // imaginary pair (s = y3'² < 0)
    // Branch signs that survive every other cylinder: +1 for y' = v/√s, −1 for −v/√s.
    bool keep_plus = true, keep_minus = true;
    for (const Other& o : others) {
      if (!keep_plus && !keep_minus) break;
      // M = y'y'ᵀ entries (affine in s, t), times S1 after t = −S0/S1.
      const Aff S{Q(0), Q(1), Q(0)}, Tt{Q(0), Q(0), Q(1)};
      const Aff* m[3][3] = {{&el.X, &el.XY, &el.XZ}, {&el.XY, &el.Y, &Tt}, {&el.XZ, &Tt, &S}};
      Aff tr{o.q.c, Q(0), Q(0)}, bMb{Q(0), Q(0), Q(0)};
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          const Q kq = o.q.A[a][b], kb = o.q.b[a] * o.q.b[b];
          tr.c0 += kq * m[a][b]->c0, tr.cs += kq * m[a][b]->cs, tr.ct += kq * m[a][b]->ct;
          bMb.c0 += kb * m[a][b]->c0, bMb.cs += kb * m[a][b]->cs, bMb.ct += kb * m[a][b]->ct;
        }
      const Poly F = times_s1(tr, el.S0, el.S1);    // S1 (yᵀQy + c)
      const Poly G = times_s1(bMb, el.S0, el.S1);   // S1 (bᵀy)²
      const Poly Pq = psub(pmul(F, F), pscale(pmul(G, el.S1), Q(4)));  // S1² ((yᵀQy + c)² − 4 (bᵀy)²)
      if (sign_at_root(Pq, el.gsf, rb) != 0) {
        keep_plus = keep_minus = false;  // neither ±y' is on this cylinder
        break;
      }
      // (yᵀQy + c) = −2 bᵀy decides the branch: with v = (y1y3, y2y3, y3²), bᵀy = bᵀv / y3.
      const Aff bv{o.q.b[0] * el.XZ.c0, o.q.b[0] * el.XZ.cs + o.q.b[2], o.q.b[0] * el.XZ.ct + o.q.b[1]};
      const Poly W = times_s1(bv, el.S0, el.S1);
      // F = S1·(yᵀQy + c) and W = S1·bᵀv share the factor S1 (≠ 0 at the root): compare their signs.
      const int sf = sign_at_root(F, el.gsf, rb);
      const int sw = sign_at_root(W, el.gsf, rb);
      // Branch + has y3 = +√s: yᵀQy + c = −2 bᵀv/√s; branch − the opposite sign. Both when both vanish.
      if (sf != -sw) keep_plus = false;
      if (sf != sw) keep_minus = false;
    }
    if (!keep_plus && !keep_minus) {
      ++excluded_pairs;
      continue;
    }
    // The centre from the exact root box, with a proven enclosure (exact interval arithmetic, see enclose()).
    const int first = static_cast<int>(out.centres.size());
    for (int sign : {+1, -1}) {
      if ((sign > 0 && !keep_plus) || (sign < 0 && !keep_minus)) continue;
      SingularCentre c;
      const Enclosure e = certified_centre(el, rb, sign, O, L, opt.position_tol, opt.max_root_bits);
      c.position = e.position;
      c.error_bound = e.bound;
      c.mirror = 2 * out.sphere_centre - c.position;
      std::string why = e.ok ? "" : e.why;
      std::ostringstream where;
      where.precision(6);
      where << "centre (" << c.position.x() << ", " << c.position.y() << ", " << c.position.z() << ")";
      c.residual = verify_on_cylinders(exact_cyl, cyl, c.position, c.error_bound, where.str(), why);
      std::tie(c.sigma_min, c.sigma_ratio) = look_at_sigma(pts, c.position);
      c.admissible = admissible(pts, c.position);
      c.cone_half_angle = c.admissible ? enclosing_cone_half_angle(pts, c.position) : kNaN;
      for (std::size_t i = 0; i < n; ++i)
        if ((pts[i] - c.position).norm() <= 1e-9 * L) c.coincides_with_point = static_cast<int>(i);
      c.certified = why.empty();
      if (!c.certified) failures.push_back(why);
      out.centres.push_back(c);
    }
    if (keep_plus && keep_minus) {
      SingularCentre &a = out.centres[static_cast<std::size_t>(first)], &b = out.centres[static_cast<std::size_t>(first + 1)];
      a.pair = first + 1;
      b.pair = first;
      a.mirror = b.position;  // 2O − C exactly, each proved (2O − C in double loses digits when |O| >> |C|)
      b.mirror = a.position;
    } else {
      ++kept_single;
    }
  }
  if (!others.empty())
    cert << "; other " << others.size() << " triple cylinders: " << excluded_pairs << " pair(s) excluded, "
         << kept_single << " kept on one side only (exact sign tests)";
  cert << "; every centre within " << opt.position_tol
       << " x (longest edge + distance from the sphere centre) of the exact one (exact interval enclosure) and "
          "re-checked on every triple cylinder";
  out.certified = failures.empty();
  if (out.certified) {
    out.certificate = cert.str();
  } else {
    // The count is exact; a position is not: the set is not certified, and says which check failed.
    std::string c = cert.str();
    c = "not certified: " + std::to_string(failures.size()) + " centre(s) failed the position check (" +
        failures.front() + "); the count itself is exact: " + c.substr(std::string("certified: ").size());
    out.certificate = c;
    out.warnings.push_back(failures.front());
  }
  // Deterministic order, independent of the coordinate change: by x, y, z.
  std::vector<std::size_t> order(out.centres.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Vec3 &p = out.centres[a].position, &q = out.centres[b].position;
    return std::make_tuple(p.x(), p.y(), p.z()) < std::make_tuple(q.x(), q.y(), q.z());
  });
  std::vector<SingularCentre> sorted;
  std::vector<int> inv(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) inv[order[i]] = static_cast<int>(i);
  for (std::size_t i : order) {
    SingularCentre c = out.centres[i];
    if (c.pair >= 0) c.pair = inv[static_cast<std::size_t>(c.pair)];
    sorted.push_back(c);
  }
  out.centres = std::move(sorted);
  std::vector<Vec3> positions;
  for (const SingularCentre& c : out.centres) positions.push_back(c.position);
  out.locus = SingularLocus::of_points(std::move(positions));
  return out;
}

}  // namespace vsing::singular

namespace vsing::singular {


SingularLocus singular_locus(const Points3& points, const SingularSetOptions& options) {
  if (points.size() == 3) return SingularLocus::of_cylinder(singularity_cylinder(points, options.degenerate_tol));
  return singular_set(points, options).locus;
}

std::string centres_csv(const SingularSet& s) {
  std::ostringstream o;
  o.precision(17);
  o << "x,y,z,sigma_min,sigma_ratio,admissible,pair,mirror_x,mirror_y,mirror_z,residual,coincides_with_point,"
       "certified,error_bound\n";
  for (const SingularCentre& c : s.centres)
    o << c.position.x() << ',' << c.position.y() << ',' << c.position.z() << ',' << c.sigma_min << ','
      << c.sigma_ratio << ',' << (c.admissible ? 1 : 0) << ',' << c.pair << ',' << c.mirror.x() << ','
      << c.mirror.y() << ',' << c.mirror.z() << ',' << c.residual << ',' << c.coincides_with_point << ','
      << (c.certified ? 1 : 0) << ',' << c.error_bound << '\n';
  return o.str();
}

Points3 study_object(std::uint64_t seed, int index, const std::string& distribution) {
  if (distribution != "uniform" && distribution != "normal")
    throw GeometryError("unknown distribution '" + distribution + "', expected 'uniform' or 'normal'");
  // splitmix64 of (seed, index): one independent stream per object.
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(index) + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  std::mt19937_64 rng(z);
  Points3 p;
  if (distribution == "uniform") {
    std::uniform_real_distribution<double> U(-1, 1);
    for (int i = 0; i < 4; ++i) p.emplace_back(U(rng), U(rng), U(rng));
  } else {
    std::normal_distribution<double> N(0, 1);
    for (int i = 0; i < 4; ++i) p.emplace_back(N(rng), N(rng), N(rng));
  }
  return p;
}

SingularSetStudy singular_set_study(int objects, std::uint64_t seed, const std::string& distribution) {
  (void)study_object(seed, 0, distribution);  // validates the distribution before any work
  SingularSetStudy st;
  st.distribution = distribution;
  st.seed = seed;
  st.rows.resize(static_cast<std::size_t>(std::max(0, objects)));
  const auto t0 = std::chrono::steady_clock::now();
  tbb::parallel_for(0, objects, [&](int i) {
    const Points3 p = study_object(seed, i, distribution);
    SingularSetStudyRow& r = st.rows[static_cast<std::size_t>(i)];
    const auto a = std::chrono::steady_clock::now();
    timespec c0{}, c1{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
    try {
      const SingularSet s = singular_set(p);
      r.centres = static_cast<int>(s.centres.size());
      for (const SingularCentre& c : s.centres) {
        r.admissible += c.admissible;
        if (!c.admissible) continue;
        const double deg = c.cone_half_angle * 180 / M_PI;
        r.cone_half_angles_deg.push_back(deg);
        r.within_30deg += deg <= 30;
        r.within_60deg += deg <= 60;
      }
      r.certified = s.certified;
      r.largest_sigma_min = s.largest_sigma_min();
      r.largest_sigma_ratio = s.largest_sigma_ratio();
    } catch (const GeometryError&) {
      r.centres = -1;  // a degenerate draw (probability zero): counted apart
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
    r.cpu_seconds = static_cast<double>(c1.tv_sec - c0.tv_sec) + 1e-9 * static_cast<double>(c1.tv_nsec - c0.tv_nsec);
  });
  st.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const SingularSetStudyRow& r : st.rows) {
    ++st.centres_histogram[r.centres];
    if (r.centres >= 0) ++st.admissible_histogram[r.admissible];
    st.certified += r.certified;
    st.cone_half_angles_deg.insert(st.cone_half_angles_deg.end(), r.cone_half_angles_deg.begin(), r.cone_half_angles_deg.end());
    st.largest_sigma_min = std::max(st.largest_sigma_min, r.largest_sigma_min);
    st.largest_sigma_ratio = std::max(st.largest_sigma_ratio, r.largest_sigma_ratio);
  }
  return st;
}

}  // namespace vsing::singular
