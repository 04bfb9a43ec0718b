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
