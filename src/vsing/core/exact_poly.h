// Univariate polynomials over Q (GMP's mpq_class): arithmetic, gcd, square-free decomposition (Yun), Sturm
// sequences, isolation of the real roots in exact rational boxes and the exact sign of a polynomial at an
// isolated root. Shared by the certified P3P (core/p3p) and the singular set's eliminant (reconstruct/).
#pragma once

#include <gmpxx.h>

#include <utility>
#include <vector>

namespace vsing::exact {

using Q = mpq_class;
using Poly = std::vector<Q>;  ///< ascending powers; the zero polynomial is empty

void trim(Poly& p);
inline int deg(const Poly& p) { return static_cast<int>(p.size()) - 1; }
Poly padd(const Poly& a, const Poly& b);
Poly pneg(Poly a);
Poly psub(const Poly& a, const Poly& b);
Poly pmul(const Poly& a, const Poly& b);
Poly pscale(Poly a, const Q& k);
Poly lin(const Q& c0, const Q& c1);     ///< c0 + c1 s
Poly prem(Poly a, const Poly& b);       ///< remainder of a / b, b ≠ 0
Poly pdiv(Poly a, const Poly& b);       ///< exact quotient (the remainder dropped)
Poly monic(Poly a);
Poly pgcd(Poly a, Poly b);              ///< monic gcd (empty when both are zero)
Poly deriv(const Poly& p);
Q peval(const Poly& p, const Q& x);
inline int psign(const Poly& p, const Q& x) { return sgn(peval(p, x)); }

/// Square-free decomposition (Yun): p = c · f_1 · f_2² · f_3³ · ..., f_k square-free and pairwise coprime.
/// Returns (k, f_k) for the non-constant factors, k ascending. p must be non-zero.
std::vector<std::pair<int, Poly>> square_free(const Poly& p);

/// Sturm sequence of a square-free p; roots counted in (a, b] by changes(a) − changes(b).
struct Sturm {
  std::vector<Poly> seq;
  explicit Sturm(const Poly& p);
  int changes(const Q& x) const;
  /// Sign changes at −∞ (side < 0) or +∞ (side > 0), from the leading coefficients alone.
  int changes_at_infinity(int side) const;
  /// Number of distinct real roots: changes_at_infinity(−1) − changes_at_infinity(+1).
  int count_real() const { return changes_at_infinity(-1) - changes_at_infinity(1); }
};

/// p scaled by a positive rational to integer coefficients with no common factor (same roots and signs).
Poly primitive(Poly p);

/// An open interval (lo, hi) holding exactly one root of a square-free polynomial, which is non-zero at lo
/// and hi (so of opposite signs there); lo == hi marks an exact rational root.
struct RootBox {
  Q lo, hi;
};

/// A split point of (lo, hi) where p is non-zero (a few fractions of the interval are tried).
Q split_point(const Poly& p, const Q& lo, const Q& hi);

/// Boxes of the roots of the square-free p in (lo, hi), ascending; vlo, vhi the Sturm changes at lo, hi.
void isolate(const Poly& p, const Sturm& st, const Q& lo, const Q& hi, int vlo, int vhi, std::vector<RootBox>& out);

/// All real roots of the square-free p (degree ≥ 1), ascending (splits at doubles where possible).
std::vector<RootBox> real_roots(const Poly& p);

/// 1 + max |p_i / p_n|: every root is inside (−bound, bound).
Q cauchy_bound(const Poly& p);

/// The root in a box of the square-free p to long-double accuracy (bisection on the long-double polynomial
/// inside the exact box: the box, not this value, is the certificate).
long double root_value(const Poly& p, const RootBox& b);

/// Shrinks the box of the root of the square-free p to neighbouring doubles around `guess` when the exact
/// signs at guess·(1 ∓ 4ε) confirm it, else by exact bisection until its width is below `rel` of its
/// magnitude. The box stays a certificate.
void refine(const Poly& p, RootBox& b, double guess, double rel = 1e-15);

/// Boxes certified around floating guesses of the roots of the square-free p: a box (g ∓ 8ε|g|) per guess
/// where p changes sign exactly; when the boxes are disjoint and as many as p's real roots (Sturm), they
/// isolate them all and are returned ascending; otherwise (a guess missing or poor) an exact isolation.
std::vector<RootBox> real_roots_near(const Poly& p, const Sturm& st, std::vector<double> guesses);

/// Exact sign of q at the root of the square-free p isolated by b (b refined in place as needed).
int sign_at_root(const Poly& q, const Poly& p, RootBox& b);

}  // namespace vsing::exact
