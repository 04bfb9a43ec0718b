// Tests of vsing/core/exact_poly: square-free decomposition, Sturm counts, isolation, refinement and signs
// at roots, on polynomials whose roots are known by construction (products of known factors).
#include "vsing/core/exact_poly.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace vsing::exact;

namespace {
Poly from(std::initializer_list<long> c) {
  Poly p;
  for (long x : c) p.push_back(Q(x));
  trim(p);
  return p;
}
Poly power(const Poly& p, int k) {
  Poly r{Q(1)};
  for (int i = 0; i < k; ++i) r = pmul(r, p);
  return r;
}
}  // namespace

TEST(ExactPoly, YunSplitsByMultiplicity) {
  // (x − 1)² (x + 2) (x² + 1)³ · 7: factors x + 2 (once), x − 1 (twice), x² + 1 (three times).
  const Poly p = pscale(pmul(pmul(power(from({-1, 1}), 2), from({2, 1})), power(from({1, 0, 1}), 3)), Q(7));
  const auto f = square_free(p);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].first, 1);
  EXPECT_EQ(f[0].second, from({2, 1}));
  EXPECT_EQ(f[1].first, 2);
  EXPECT_EQ(f[1].second, from({-1, 1}));
  EXPECT_EQ(f[2].first, 3);
  EXPECT_EQ(f[2].second, from({1, 0, 1}));
  EXPECT_TRUE(square_free(from({5})).empty());
  EXPECT_THROW(square_free(Poly{}), std::invalid_argument);
}

TEST(ExactPoly, IsolatesEveryRealRootOnce) {
  // (3x + 1)(x − 1)(x − 2)(x − 3)(x² + 4): real roots −1/3, 1, 2, 3.
  const Poly p = pmul(pmul(pmul(from({1, 3}), from({-1, 1})), pmul(from({-2, 1}), from({-3, 1}))), from({4, 0, 1}));
  const auto boxes = real_roots(p);
  const Q want[] = {Q(-1, 3), Q(1), Q(2), Q(3)};
  ASSERT_EQ(boxes.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const auto& b = boxes[static_cast<std::size_t>(i)];
    EXPECT_TRUE(b.lo == b.hi ? b.lo == want[i] : b.lo < want[i] && b.hi > want[i]) << i;
    EXPECT_NEAR(static_cast<double>(root_value(p, b)), want[i].get_d(), 1e-15);
  }
  const Sturm st(p);
  EXPECT_EQ(st.changes(Q(0)) - st.changes(Q(5, 2)), 2);  // 1 and 2 in (0, 5/2]
  EXPECT_TRUE(real_roots(from({1, 0, 1})).empty());
}

TEST(ExactPoly, RefinesToNeighbouringDoublesAndSignsAtTheRoot) {
  const Poly p = from({-2, 0, 1});  // ±√2
  auto boxes = real_roots(p);
  ASSERT_EQ(boxes.size(), 2u);
  RootBox b = boxes[1];
  refine(p, b, 1.4);  // a poor guess: exact bisection
  EXPECT_LE(Q(b.hi - b.lo).get_d(), 1e-15 * 1.5);
  EXPECT_LT(b.lo.get_d(), std::sqrt(2.0) + 1e-15);
  EXPECT_GT(b.hi.get_d(), std::sqrt(2.0) - 1e-15);
  RootBox c = boxes[1];
  refine(p, c, std::sqrt(2.0));  // a good guess: two exact signs
  EXPECT_LE(Q(c.hi - c.lo).get_d(), 1e-14);
  EXPECT_EQ(sign_at_root(from({-1, 1}), p, c), 1);      // √2 − 1 > 0
  EXPECT_EQ(sign_at_root(from({-2, 0, 1}), p, c), 0);   // the root itself
  EXPECT_EQ(sign_at_root(pmul(from({-2, 0, 1}), from({3, 1})), p, c), 0);
  RootBox d = boxes[0];
  EXPECT_EQ(sign_at_root(from({0, 1}), p, d), -1);     // −√2 < 0
  // A sign decided against a polynomial with a root very close to the isolated one: x − 1414213/1000000.
  RootBox e = boxes[1];
  Poly q{Q(-1414213, 1000000), Q(1)};
  EXPECT_EQ(sign_at_root(q, p, e), 1);
}

// Known polynomials, each with its closed-form roots as the reference.
TEST(ExactPoly, WilkinsonsPolynomialHasItsTwentyIntegerRoots) {
  // W(x) = (x − 1)(x − 2)…(x − 20), expanded to its (huge) integer coefficients: the classic ill-conditioned
  // case for floating root finders (a relative change of 2^−23 in one coefficient makes roots complex).
  Poly w{Q(1)};
  for (int k = 1; k <= 20; ++k) w = pmul(w, from({-k, 1}));
  ASSERT_EQ(deg(w), 20);
  EXPECT_EQ(Sturm(w).count_real(), 20);
  const auto boxes = real_roots(w);
  ASSERT_EQ(boxes.size(), 20u);
  for (int k = 1; k <= 20; ++k) {
    const RootBox& b = boxes[static_cast<std::size_t>(k - 1)];
    EXPECT_TRUE(b.lo == b.hi ? b.lo == Q(k) : b.lo < Q(k) && b.hi > Q(k)) << k;
  }
  // Perturbed as Wilkinson did: x^19 coefficient −210 − 2^−23. Ten real roots remain (1 … 8 and two near
  // 20.85 and 8.9; his table: roots 10 … 19 become five complex pairs), counted exactly.
  Poly wp = w;
  wp[19] -= Q(1, 1 << 23);
  EXPECT_EQ(Sturm(wp).count_real(), 10);
}

TEST(ExactPoly, ChebyshevRootsToTheLastBit) {
  // T_12 by T_{k+1} = 2x T_k − T_{k−1}: roots cos((2j − 1)π / 24), j = 1 … 12, all simple in (−1, 1).
  Poly t0 = from({1}), t1 = from({0, 1});
  for (int k = 1; k < 12; ++k) {
    const Poly t2 = psub(pmul(from({0, 2}), t1), t0);
    t0 = t1;
    t1 = t2;
  }
  ASSERT_EQ(deg(t1), 12);
  auto boxes = real_roots(t1);
  ASSERT_EQ(boxes.size(), 12u);
  for (int j = 1; j <= 12; ++j) {
    const double want = std::cos((2 * (13 - j) - 1) * M_PI / 24);  // ascending
    RootBox& b = boxes[static_cast<std::size_t>(j - 1)];
    refine(t1, b, want);
    EXPECT_TRUE(b.lo.get_d() <= want + 2e-16 && b.hi.get_d() >= want - 2e-16) << j;
    EXPECT_NEAR(static_cast<double>(root_value(t1, b)), want, 4e-16) << j;
  }
}

TEST(ExactPoly, MignottesCloseRootsAreSeparated) {
  // Mignotte: x^8 − 2 (10 x − 1)² has two real roots within ~2·10^−5 of 1/10 (their gap is of order
  // 2 a^−(n+2)/2 = 2e-5 for a = 10, n = 8), the hard case for isolation in floating point. By hand:
  // p(1/10) = 1e-8 > 0 while p(1/10 ± 1e-4) = 1e-8 (1 ± 1e-3)^8 − 2e-6 < 0, so one root on each side of 1/10
  // within 1e-4; p(0) = −2 < 0 and p → +∞ on both sides, so one more root on each side: four in all.
  const Poly sq = pmul(from({-1, 10}), from({-1, 10}));
  Poly p = pscale(sq, Q(-2));
  Poly x8(9, Q(0));
  x8[8] = Q(1);
  p = padd(p, x8);
  EXPECT_EQ(Sturm(p).count_real(), 4);
  const auto boxes = real_roots(p);
  ASSERT_EQ(boxes.size(), 4u);
  // Exactly two isolated in (0.09, 0.11), on either side of 1/10 (where p = 1e-8 > 0).
  int near = 0;
  for (const RootBox& b : boxes) near += b.lo > Q(9, 100) && b.hi < Q(11, 100);
  EXPECT_EQ(near, 2);
  EXPECT_GT(peval(p, Q(1, 10)), 0);
  const Sturm st(p);
  EXPECT_EQ(st.changes(Q(9, 100)) - st.changes(Q(1, 10)), 1);
  EXPECT_EQ(st.changes(Q(1, 10)) - st.changes(Q(11, 100)), 1);
}
