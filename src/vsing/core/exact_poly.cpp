// Exact univariate polynomials over Q: the arithmetic, Yun's square-free decomposition, Sturm sequences,
// root isolation and refinement (docs/design.md; used by core/p3p and singular/singular_set).
#include "vsing/core/exact_poly.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vsing::exact {

void trim(Poly& p) {
  while (!p.empty() && sgn(p.back()) == 0) p.pop_back();
}
Poly padd(const Poly& a, const Poly& b) {
  Poly r(std::max(a.size(), b.size()));
  for (std::size_t i = 0; i < a.size(); ++i) r[i] += a[i];
  for (std::size_t i = 0; i < b.size(); ++i) r[i] += b[i];
  trim(r);
  return r;
}
Poly pneg(Poly a) {
  for (Q& c : a) c = -c;
  return a;
}
Poly psub(const Poly& a, const Poly& b) { return padd(a, pneg(b)); }
Poly pmul(const Poly& a, const Poly& b) {
  if (a.empty() || b.empty()) return {};
  Poly r(a.size() + b.size() - 1);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  trim(r);
  return r;
}
Poly pscale(Poly a, const Q& k) {
  for (Q& c : a) c *= k;
  trim(a);
  return a;
}
Poly lin(const Q& c0, const Q& c1) {
  Poly p{c0, c1};
  trim(p);
  return p;
}
Poly prem(Poly a, const Poly& b) {
  while (deg(a) >= deg(b) && !a.empty()) {
    const Q k = a.back() / b.back();
    const int sh = deg(a) - deg(b);
    for (int i = 0; i <= deg(b); ++i) a[static_cast<std::size_t>(i + sh)] -= k * b[static_cast<std::size_t>(i)];
    trim(a);
  }
  return a;
}
Poly pdiv(Poly a, const Poly& b) {
  if (deg(a) < deg(b)) return {};
  Poly q(static_cast<std::size_t>(deg(a) - deg(b) + 1));
  while (!a.empty() && deg(a) >= deg(b)) {
    const Q k = a.back() / b.back();
    const int sh = deg(a) - deg(b);
    q[static_cast<std::size_t>(sh)] = k;
    for (int i = 0; i <= deg(b); ++i) a[static_cast<std::size_t>(i + sh)] -= k * b[static_cast<std::size_t>(i)];
    a.pop_back();
    trim(a);
  }
  trim(q);
  return q;
}
Poly monic(Poly a) {
  if (a.empty()) return a;
  const Q k = a.back();
  for (Q& c : a) c /= k;
  return a;
}
Poly pgcd(Poly a, Poly b) {
  // Remainders made primitive (a positive rational factor) keep the numbers short; the gcd is made monic.
  a = primitive(std::move(a));
  b = primitive(std::move(b));
  while (!b.empty()) {
    Poly r = prem(a, b);
    a = std::move(b);
    b = primitive(std::move(r));
  }
  return monic(a);
}
Poly deriv(const Poly& p) {
  Poly d;
  for (std::size_t i = 1; i < p.size(); ++i) d.push_back(p[i] * static_cast<long>(i));
  trim(d);
  return d;
}
Q peval(const Poly& p, const Q& x) {
  Q r = 0;
  for (std::size_t i = p.size(); i-- > 0;) r = r * x + p[i];
  return r;
}

std::vector<std::pair<int, Poly>> square_free(const Poly& p) {
  if (p.empty()) throw std::invalid_argument("exact::square_free: the zero polynomial");
  std::vector<std::pair<int, Poly>> out;
  if (deg(p) < 1) return out;
  const Poly dp = deriv(p);
  const Poly a0 = pgcd(p, dp);
  Poly b = pdiv(p, a0), c = pdiv(dp, a0);
  Poly d = psub(c, deriv(b));
  for (int k = 1; deg(b) >= 1; ++k) {
    const Poly a = pgcd(b, d);
    if (deg(a) >= 1) out.emplace_back(k, a);
    b = pdiv(b, a);
    c = pdiv(d, a);
    d = psub(c, deriv(b));
  }
  return out;
}

Sturm::Sturm(const Poly& p) {
  // Each member scaled by a positive rational to a primitive integer polynomial: the same signs everywhere,
  // far shorter numbers than the plain remainders over Q.
  seq.push_back(primitive(p));
  seq.push_back(primitive(deriv(p)));
  while (!seq.back().empty()) {
    Poly r = primitive(pneg(prem(seq[seq.size() - 2], seq.back())));
    if (r.empty()) break;
    seq.push_back(std::move(r));
  }
  if (seq.back().empty()) seq.pop_back();
}

int Sturm::changes(const Q& x) const {
  int v = 0, last = 0;
  for (const Poly& p : seq) {
    const int s = psign(p, x);
    if (s == 0) continue;
    if (last != 0 && s != last) ++v;
    last = s;
  }
  return v;
}

int Sturm::changes_at_infinity(int side) const {
  int v = 0, last = 0;
  for (const Poly& p : seq) {
    if (p.empty()) continue;
    int s = sgn(p.back());
    if (side < 0 && deg(p) % 2 == 1) s = -s;
    if (last != 0 && s != last) ++v;
    last = s;
  }
  return v;
}

Poly primitive(Poly p) {
  trim(p);
  if (p.empty()) return p;
  mpz_class den = 1, num = 0;
  for (const Q& c : p) den = lcm(den, mpz_class(c.get_den()));
  for (Q& c : p) {
    c *= den;
    num = gcd(num, mpz_class(c.get_num()));
  }
  for (Q& c : p) c /= num;
  return p;
}

Q split_point(const Poly& p, const Q& lo, const Q& hi) {
  static const int num[] = {1, 3, 5, 7, 9, 11, 13, 15};
  for (int k : num) {
    const Q m = lo + (hi - lo) * Q(k, 16) + (hi - lo) * Q(1, 1000003);
    if (psign(p, m) != 0) return m;
  }
  return (lo + hi) / 2;  // p has at most deg(p) roots: unreachable for degree < 8
}

void isolate(const Poly& p, const Sturm& st, const Q& lo, const Q& hi, int vlo, int vhi, std::vector<RootBox>& out) {
  const int n = vlo - vhi;
  if (n <= 0) return;
  if (n == 1) {
    out.push_back({lo, hi});
    return;
  }
  const Q m = split_point(p, lo, hi);
  const int vm = st.changes(m);
  isolate(p, st, lo, m, vlo, vm, out);
  isolate(p, st, m, hi, vm, vhi, out);
}

Q cauchy_bound(const Poly& p) {
  Q m = 0;
  for (int i = 0; i < deg(p); ++i) m = std::max(m, Q(abs(p[static_cast<std::size_t>(i)] / p.back())));
  return m + 1;
}

namespace {
// A split of (lo, hi) where p ≠ 0: the midpoint of the rounded ends (short numbers), else split_point.
Q short_split(const Poly& p, const Q& lo, const Q& hi) {
  const Q m((lo.get_d() + hi.get_d()) / 2);
  if (m > lo && m < hi && psign(p, m) != 0) return m;
  return split_point(p, lo, hi);
}
void isolate_short(const Poly& p, const Sturm& st, const Q& lo, const Q& hi, int vlo, int vhi,
                   std::vector<RootBox>& out) {
  const int n = vlo - vhi;
  if (n <= 0) return;
  if (n == 1) {
    out.push_back({lo, hi});
    return;
  }
  const Q m = short_split(p, lo, hi);
  const int vm = st.changes(m);
  isolate_short(p, st, lo, m, vlo, vm, out);
  isolate_short(p, st, m, hi, vm, vhi, out);
}
}  // namespace

std::vector<RootBox> real_roots(const Poly& p) {
  std::vector<RootBox> out;
  if (deg(p) < 1) return out;
  const Sturm st(p);
  // A power of two above the Cauchy bound (a short number, and p ≠ 0 there).
  const double bd = cauchy_bound(p).get_d();
  const Q bound(std::ldexp(1.0, std::ilogb(bd) + 2));
  isolate_short(p, st, -bound, bound, st.changes(-bound), st.changes(bound), out);
  return out;
}

std::vector<RootBox> real_roots_near(const Poly& p, const Sturm& st, std::vector<double> guesses) {
  const int n = st.count_real();
  std::sort(guesses.begin(), guesses.end());
  std::vector<RootBox> out;
  double prev_hi = -std::numeric_limits<double>::infinity();
  for (double g : guesses) {
    if (!std::isfinite(g)) continue;
    const double d = 8 * std::numeric_limits<double>::epsilon() * std::abs(g) + 1e-300;
    const double lo = g - d, hi = g + d;
    if (!(lo > prev_hi)) continue;
    const int slo = psign(p, Q(lo)), shi = psign(p, Q(hi));
    if (slo * shi < 0) {
      out.push_back({Q(lo), Q(hi)});
      prev_hi = hi;
    } else if (psign(p, Q(g)) == 0) {
      out.push_back({Q(g), Q(g)});
      prev_hi = g;
    }
  }
  if (static_cast<int>(out.size()) == n) return out;
  out = real_roots(p);
  for (std::size_t i = 0; i < out.size(); ++i) {
    double best = 0;
    double bd = std::numeric_limits<double>::infinity();
    const double mid = root_value(p, out[i]);
    for (double g : guesses)
      if (std::abs(g - mid) < bd) {
        bd = std::abs(g - mid);
        best = g;
      }
    refine(p, out[i], bd < 1e-6 * (1 + std::abs(mid)) ? best : mid);
  }
  return out;
}

long double root_value(const Poly& p, const RootBox& b) {
  if (b.lo == b.hi) return static_cast<long double>(b.lo.get_d());
  std::vector<long double> c;
  for (const Q& q : p) c.push_back(static_cast<long double>(q.get_d()));
  auto f = [&](long double x) {
    long double r = 0;
    for (std::size_t i = c.size(); i-- > 0;) r = r * x + c[i];
    return r;
  };
  long double lo = b.lo.get_d(), hi = b.hi.get_d();
  const int slo = psign(p, b.lo);
  for (int it = 0; it < 200 && hi - lo > 0; ++it) {
    const long double m = 0.5L * (lo + hi);
    if (m <= lo || m >= hi) break;
    const long double fm = f(m);
    if (fm == 0) return m;
    if ((fm > 0) == (slo > 0)) {
      lo = m;
    } else {
      hi = m;
    }
  }
  return 0.5L * (lo + hi);
}

void refine(const Poly& p, RootBox& b, double guess, double rel) {
  if (b.lo == b.hi) return;
  if (std::isfinite(guess)) {
    const Q g(guess);
    if (g > b.lo && g < b.hi) {
      if (psign(p, g) == 0) {
        b.lo = b.hi = g;
        return;
      }
      const double d = 4 * std::numeric_limits<double>::epsilon() * std::abs(guess);
      if (d > 0) {
        const Q lo(guess - d), hi(guess + d);
        if (lo > b.lo && hi < b.hi && psign(p, lo) * psign(p, hi) < 0) {
          b.lo = lo;
          b.hi = hi;
          return;
        }
      }
    }
  }
  const int slo = psign(p, b.lo);
  for (int it = 0; it < 400; ++it) {
    const Q w = b.hi - b.lo;
    const Q mag = std::max(Q(abs(b.lo)), Q(abs(b.hi)));
    if (w <= mag * Q(rel) || w < Q(1e-300)) return;
    // Midpoints rounded to doubles keep the numbers short (any rational in the box is a valid split).
    Q m((b.lo.get_d() + b.hi.get_d()) / 2);
    if (!(m > b.lo && m < b.hi)) m = (b.lo + b.hi) / 2;
    const int s = psign(p, m);
    if (s == 0) {
      b.lo = b.hi = m;
      return;
    }
    if (s == slo) {
      b.lo = m;
    } else {
      b.hi = m;
    }
  }
}

int sign_at_root(const Poly& q, const Poly& p, RootBox& b) {
  if (q.empty()) return 0;
  if (b.lo == b.hi) return psign(q, b.lo);
  // Quick path: q of degree ≤ 2, monotone on [lo, hi] (its vertex outside), the same non-zero sign at both ends.
  if (deg(q) <= 2) {
    bool monotone = deg(q) <= 1;
    if (!monotone) {
      const Q vertex = -q[1] / (2 * q[2]);
      monotone = vertex < b.lo || vertex > b.hi;
    }
    const int slo = psign(q, b.lo);
    if (monotone && slo != 0 && slo == psign(q, b.hi)) return slo;
  }
  const Poly g = pgcd(p, q);
  // g | p, so g has at most the one root of p in (lo, hi): a sign change of g there means q(root) = 0.
  if (deg(g) >= 1 && psign(g, b.lo) * psign(g, b.hi) < 0) return 0;
  // q(root) ≠ 0: bisect until q has no root in [lo, hi] (its Sturm count), then its sign at lo is the answer.
  const Poly qs = pdiv(q, pgcd(q, deriv(q)));  // square-free part: same roots, Sturm applies
  if (deg(qs) < 1) return psign(q, b.lo);
  const Sturm sq(qs);
  for (int it = 0; it < 400; ++it) {
    if (psign(qs, b.lo) != 0 && psign(qs, b.hi) != 0 && sq.changes(b.lo) == sq.changes(b.hi)) return psign(q, b.lo);
    const Q m = split_point(p, b.lo, b.hi);
    if (psign(p, b.lo) * psign(p, m) < 0) {
      b.hi = m;
    } else {
      b.lo = m;
    }
  }
  throw std::logic_error("exact::sign_at_root: sign at an algebraic root not decided in 400 bisections");
}

}  // namespace vsing::exact
