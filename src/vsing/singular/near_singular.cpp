// Near-singular centres: local minima of σ_min/σ_max seeded by the exact centres of four-point subsets.
#include "vsing/singular/near_singular.h"

#include <nlopt.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include <tbb/parallel_for.h>

#include "vsing/singular/singular_set.h"
#include "vsing/singular/visibility.h"

namespace vsing::singular {

namespace {

struct Objective {
  const Points3* points;
  Vec3 centroid;
  double cos_max;  ///< every point within acos(cos_max) of the look-at axis
  long evaluations = 0;
};

// The ratio where it measures conditioning: σ_max grows as 1/Z, so a point whose depth tends to 0 (seen at
// 90° from the axis, or at the camera centre) drives σ_min/σ_max to 0 without any rank loss. Outside the
// cone of half-angle acos(cos_max) around the look-at axis the ratio is not taken (NaN).
double guarded_ratio(const Points3& pts, const Vec3& centroid, double cos_max, const Vec3& c) {
  const Vec3 axis = centroid - c;
  const double an = axis.norm();
  if (!(an > 0)) return std::numeric_limits<double>::quiet_NaN();
  for (const Vec3& p : pts) {
    const Vec3 d = p - c;
    const double dn = d.norm();
    if (!(dn > 0) || d.dot(axis) < cos_max * dn * an) return std::numeric_limits<double>::quiet_NaN();
  }
  return look_at_sigma(pts, c).second;
}

// log of the ratio (well scaled from 1e-17 to 1); a large value outside the measured region.
double objective(unsigned n, const double* x, double* grad, void* data) {
  (void)n;
  (void)grad;  // derivative-free
  auto* o = static_cast<Objective*>(data);
  ++o->evaluations;
  const double r = guarded_ratio(*o->points, o->centroid, o->cos_max, Vec3(x[0], x[1], x[2]));
  return std::isfinite(r) && r > 0 ? std::log(r) : (r == 0 ? -800.0 : 50.0);
}

struct Minimum {
  Vec3 position;
  double ratio;
  std::array<int, 4> subset;
};

}  // namespace

NearSingularSet near_singular_set(const Points3& pts, const NearSingularOptions& opt) {
  const int n = static_cast<int>(pts.size());
  if (n < 4)
    throw GeometryError("near_singular_set: expected at least 4 points (three points: every centre on the cylinder is singular), found " +
                        std::to_string(n));
  if (!(opt.tau > 0 && opt.tau < 1)) throw GeometryError("near_singular_set: tau must be in (0, 1)");
  if (opt.max_subsets < 1) throw GeometryError("near_singular_set: max_subsets must be >= 1");
  if (!(opt.merge_tol > 0)) throw GeometryError("near_singular_set: merge_tol must be > 0");
  if (opt.max_evaluations < 10) throw GeometryError("near_singular_set: max_evaluations must be >= 10");
  if (!(opt.max_angle > 0 && opt.max_angle < M_PI / 2))
    throw GeometryError("near_singular_set: max_angle must be in (0, 90) degrees");
  // Validate the whole set as the exact solver does (repeated points, collinear triples: GeometryError).
  check_singular_input(pts);
  double edge = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) edge = std::max(edge, (pts[i] - pts[j]).norm());
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& p : pts) centroid += p;
  centroid /= static_cast<double>(n);

  // The four-point subsets by decreasing volume (ties by index): the best conditioned exact sets first.
  std::vector<std::array<int, 4>> subsets;
  std::vector<double> volume;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      for (int c = b + 1; c < n; ++c)
        for (int d = c + 1; d < n; ++d) {
          Mat3 M;
          M << pts[b] - pts[a], pts[c] - pts[a], pts[d] - pts[a];
          subsets.push_back({a, b, c, d});
          volume.push_back(std::abs(M.determinant()));
        }
  std::vector<std::size_t> order(subsets.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return volume[i] > volume[j]; });
  const std::size_t K = std::min(order.size(), static_cast<std::size_t>(opt.max_subsets));

  // Each subset's exact centres, minimized from in parallel; results by subset, so thread-count independent.
  std::vector<std::vector<Minimum>> found(K);
  std::vector<int> seeds(K, 0);
  tbb::parallel_for(std::size_t(0), K, [&](std::size_t k) {
    const std::array<int, 4>& s = subsets[order[k]];
    if (volume[order[k]] <= 1e-9 * edge * edge * edge) return;  // coplanar four: no isolated centres
    Points3 four;
    for (int i : s) four.push_back(pts[static_cast<std::size_t>(i)]);
    SingularSet ex;
    try {
      ex = singular_set(four);
    } catch (const GeometryError&) {
      return;
    }
    for (const SingularCentre& c : ex.centres) {
      if (c.coincides_with_point >= 0) continue;
      ++seeds[k];
      Objective o{&pts, centroid, std::cos(opt.max_angle), 0};
      nlopt_opt nl = nlopt_create(NLOPT_LN_BOBYQA, 3);
      nlopt_set_min_objective(nl, objective, &o);
      // The ratio falls to 0 at infinity (every point's image merges), so a minimum is local only inside a
      // ball: a box of half-width 2 % of (edge + the seed's distance to the centroid) around the seed; a minimum
      // on its boundary is not an interior local minimum and is dropped.
      const double half = 0.02 * (edge + (c.position - centroid).norm());
      double x[3] = {c.position.x(), c.position.y(), c.position.z()};
      double lo[3], hi[3];
      for (int a = 0; a < 3; ++a) lo[a] = x[a] - half, hi[a] = x[a] + half;
      nlopt_set_lower_bounds(nl, lo);
      nlopt_set_upper_bounds(nl, hi);
      double step[3] = {0.05 * half, 0.05 * half, 0.05 * half};
      nlopt_set_initial_step(nl, step);
      nlopt_set_xtol_abs1(nl, 1e-12 * edge);
      nlopt_set_maxeval(nl, opt.max_evaluations);
      double f = 0;
      nlopt_optimize(nl, x, &f);  // a stopped run (maxeval, roundoff) keeps its best point: still a candidate
      nlopt_destroy(nl);
      const Vec3 p(x[0], x[1], x[2]);
      bool interior = true;
      for (int a = 0; a < 3; ++a) interior = interior && x[a] > lo[a] + 1e-3 * half && x[a] < hi[a] - 1e-3 * half;
      if (!interior) continue;
      const double r = guarded_ratio(pts, centroid, std::cos(opt.max_angle), p);
      if (std::isfinite(r)) found[k].push_back({p, r, s});
    }
  });

  NearSingularSet out;
  out.tau = opt.tau;
  out.subsets = static_cast<int>(K);
  out.smallest_ratio = std::numeric_limits<double>::infinity();
  std::vector<Minimum> minima;
  for (std::size_t k = 0; k < K; ++k) {
    out.seeds += seeds[k];
    for (const Minimum& m : found[k]) {
      bool merged = false;
      for (Minimum& q : minima)
        if ((q.position - m.position).norm() <= opt.merge_tol * edge) {
          if (m.ratio < q.ratio) q = m;
          merged = true;
          break;
        }
      if (!merged) minima.push_back(m);
    }
  }
  out.local_minima = static_cast<int>(minima.size());
  for (const Minimum& m : minima) {
    out.smallest_ratio = std::min(out.smallest_ratio, m.ratio);
    if (!(m.ratio < opt.tau)) continue;
    NearCentre c;
    c.position = m.position;
    c.sigma_ratio = m.ratio;
    c.subset = m.subset;
    c.cone_half_angle = enclosing_cone_half_angle(pts, m.position);
    c.admissible = std::isfinite(c.cone_half_angle);
    out.centres.push_back(c);
  }
  std::stable_sort(out.centres.begin(), out.centres.end(),
                   [](const NearCentre& a, const NearCentre& b) { return a.sigma_ratio < b.sigma_ratio; });
  return out;
}

}  // namespace vsing::singular
