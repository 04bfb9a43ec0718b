// Isolated singular positions of n >= 4 points: σ_min/σ_max minima over a box.
#include "vsing/reconstruct/isolated.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>

#include "vsing/core/interaction.h"
#include "vsing/core/metrics.h"
#include "vsing/core/pose.h"
#include "vsing/core/projection.h"

namespace vsing::reconstruct {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
Vec3 centroid_of(const Points3& p) {
  Vec3 m = Vec3::Zero();
  for (const Vec3& q : p) m += q;
  return m / static_cast<double>(p.size());
}
}  // namespace

SweepBox auto_box_any(const Points3& pts, const AutoBoxOptions& o) {
  if (pts.size() == 3) return auto_box(pts, o);
  if (pts.size() < 3) throw GeometryError("need at least three points, got " + std::to_string(pts.size()));
  const Vec3 c = centroid_of(pts);
  Mat3 C = Mat3::Zero();
  double rmax = 0;
  for (const Vec3& p : pts) {
    C += (p - c) * (p - c).transpose();
    rmax = std::max(rmax, (p - c).norm());
  }
  if (!(rmax > 0)) throw GeometryError("all object points coincide");
  Eigen::SelfAdjointEigenSolver<Mat3> es(C);
  if (es.eigenvalues()[1] <= 1e-18 * rmax * rmax * static_cast<double>(pts.size()))
    throw GeometryError("the object points are collinear: L is singular at every pose");
  SweepBox box;
  box.w_R_b.col(0) = es.eigenvectors().col(2);
  box.w_R_b.col(2) = es.eigenvectors().col(0);  // normal of the best plane
  box.w_R_b.col(1) = box.w_R_b.col(2).cross(box.w_R_b.col(0));
  const Vec3 lo(-o.half_width * rmax, -o.half_width * rmax, o.h_min * rmax);
  const Vec3 hi(o.half_width * rmax, o.half_width * rmax, o.h_max * rmax);
  box.origin = c + box.w_R_b * lo;
  const Vec3 size = hi - lo;
  const double h = size.maxCoeff() / o.cells;
  for (int k = 0; k < 3; ++k) {
    box.n[k] = std::max(2, static_cast<int>(std::ceil(size[k] / h - 1e-9)) + 1);
    box.step[k] = size[k] / (box.n[k] - 1);
  }
  return box;
}

namespace {
bool features_at(const Points3& pts, const Vec3& w_c, Features& f) {
  const Vec3 c = centroid_of(pts);
  double scale = 0;
  for (const Vec3& p : pts) scale = std::max(scale, (p - c).norm());
  if (!((w_c - c).norm() > 1e-12 * scale)) return false;
  // Points well in front (Z >= 0.05 |c − centroid|): σ_max → ∞ as a depth → 0, which would fake a
  // vanishing σ_min/σ_max.
  return try_observe(look_at(w_c, c), pts, f, 0.05 * (w_c - c).norm());
}
}  // namespace

double sigma_ratio(const Points3& pts, const Vec3& w_c) {
  Features f;
  if (!features_at(pts, w_c, f)) return kNaN;
  const Metrics m = compute_metrics(interaction_matrix(f), VecX::Ones(2 * f.size()));
  return m.sigma_max() > 0 ? m.sigma_min() / m.sigma_max() : kNaN;
}

std::size_t IsolatedReport::singular_count() const {
  return static_cast<std::size_t>(std::count_if(minima.begin(), minima.end(), [](const auto& m) { return m.singular; }));
}

std::string IsolatedReport::verdict() const {
  return singular_count() ? "isolated singular positions found" : "no singular position in the box";
}

IsolatedReport find_isolated_singularities(const Points3& pts, const SweepBox& box, double singular_ratio,
                                           int max_minima) {
  IsolatedReport rep;
  rep.box = box;
  rep.points = pts.size();
  rep.nodes = box.size();
  std::vector<double> v(box.size(), kNaN);
  tbb::parallel_for(tbb::blocked_range<int>(0, box.n[2]), [&](const tbb::blocked_range<int>& rk) {
    for (int k = rk.begin(); k < rk.end(); ++k)
      for (int j = 0; j < box.n[1]; ++j)
        for (int i = 0; i < box.n[0]; ++i) v[box.index(i, j, k)] = sigma_ratio(pts, box.node(i, j, k));
  });
  rep.grid_min_ratio = std::numeric_limits<double>::infinity();
  struct Cand {
    double val;
    int i, j, k;
  };
  std::vector<Cand> cands;
  for (int k = 0; k < box.n[2]; ++k)
    for (int j = 0; j < box.n[1]; ++j)
      for (int i = 0; i < box.n[0]; ++i) {
        const double f = v[box.index(i, j, k)];
        if (!std::isfinite(f)) continue;
        if (f < rep.grid_min_ratio) {
          rep.grid_min_ratio = f;
          rep.grid_argmin = box.node(i, j, k);
        }
        bool is_min = true;
        for (int dk = -1; dk <= 1 && is_min; ++dk)
          for (int dj = -1; dj <= 1 && is_min; ++dj)
            for (int di = -1; di <= 1 && is_min; ++di) {
              const int a = i + di, b = j + dj, c = k + dk;
              if ((!di && !dj && !dk) || a < 0 || b < 0 || c < 0 || a >= box.n[0] || b >= box.n[1] || c >= box.n[2])
                continue;
              const double g = v[box.index(a, b, c)];
              // strict on "earlier" neighbours so that plateaus give one minimum
              const bool earlier = box.index(a, b, c) < box.index(i, j, k);
              if (std::isfinite(g) && (earlier ? g <= f : g < f)) is_min = false;
            }
        if (is_min) cands.push_back({f, i, j, k});
      }
  std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) {
    return a.val < b.val || (a.val == b.val && std::tie(a.k, a.j, a.i) < std::tie(b.k, b.j, b.i));
  });
  if (static_cast<int>(cands.size()) > max_minima) cands.resize(static_cast<std::size_t>(max_minima));
  for (const Cand& c : cands) {
    const Vec3 p0 = box.node(c.i, c.j, c.k);
    struct Data {
      const Points3* pts;
      const SweepBox* box;
      Vec3 p0;
    } d{&pts, &box, p0};
    auto obj = [](const std::vector<double>& x, std::vector<double>&, void* data) {
      const auto* D = static_cast<const Data*>(data);
      const Vec3 p = D->p0 + D->box->w_R_b * Vec3(x[0] * D->box->step[0], x[1] * D->box->step[1], x[2] * D->box->step[2]);
      const double r = sigma_ratio(*D->pts, p);
      return std::isfinite(r) ? r : 1e30;
    };
    nlopt::opt opt(nlopt::LN_BOBYQA, 3);
    opt.set_lower_bounds(std::vector<double>(3, -1.0));
    opt.set_upper_bounds(std::vector<double>(3, 1.0));
    opt.set_min_objective(obj, &d);
    opt.set_xtol_abs(1e-10);
    opt.set_maxeval(600);
    opt.set_initial_step(0.25);
    std::vector<double> x(3, 0.0);
    double f = c.val;
    try {
      opt.optimize(x, f);
    } catch (const nlopt::roundoff_limited&) {
    }
    SingularCandidate s;
    s.position = p0 + box.w_R_b * Vec3(x[0] * box.step[0], x[1] * box.step[1], x[2] * box.step[2]);
    s.ratio = sigma_ratio(pts, s.position);
    if (!(s.ratio <= c.val)) {  // refinement failed: keep the node
      s.position = p0;
      s.ratio = c.val;
    }
    Features ft;
    features_at(pts, s.position, ft);
    s.sigma_min = compute_metrics(interaction_matrix(ft), VecX::Ones(2 * ft.size())).sigma_min();
    s.singular = s.ratio <= singular_ratio;
    bool dup = false;
    for (const auto& m : rep.minima) dup = dup || (m.position - s.position).norm() < 0.5 * box.step.minCoeff();
    if (!dup) rep.minima.push_back(s);
  }
  std::stable_sort(rep.minima.begin(), rep.minima.end(), [](const auto& a, const auto& b) { return a.ratio < b.ratio; });
  return rep;
}

}  // namespace vsing::reconstruct
