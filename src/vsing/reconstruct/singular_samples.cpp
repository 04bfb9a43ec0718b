// Zero crossings of a signed field on a grid, σ_min valleys, and grid recognition in point clouds.
#include "vsing/reconstruct/singular_samples.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "vsing/io/input_error.h"

namespace vsing::reconstruct {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct GridView {
  const GridField& g;
  double at(int i, int j, int k) const {
    const auto& n = g.box.n;
    if (i < 0 || j < 0 || k < 0 || i >= n[0] || j >= n[1] || k >= n[2]) return kNaN;
    return g.value[g.box.index(i, j, k)];
  }
  double along(const Eigen::Vector3i& c, int d, int off) const {
    Eigen::Vector3i q = c;
    q[d] += off;
    return at(q[0], q[1], q[2]);
  }
  /// Grid gradient at a node in the box frame: central differences, one-sided at borders / next to NaN.
  Vec3 gradient(const Eigen::Vector3i& c) const {
    Vec3 gr = Vec3::Zero();
    const double f0 = along(c, 0, 0);
    for (int d = 0; d < 3; ++d) {
      const double fp = along(c, d, 1), fm = along(c, d, -1), h = g.box.step[d];
      if (std::isfinite(fp) && std::isfinite(fm)) gr[d] = (fp - fm) / (2 * h);
      else if (std::isfinite(fp)) gr[d] = (fp - f0) / h;
      else if (std::isfinite(fm)) gr[d] = (f0 - fm) / h;
    }
    return gr;
  }
};

Vec3 node_of(const SweepBox& b, const Eigen::Vector3i& c) { return b.node(c[0], c[1], c[2]); }

Vec3 unit_or_zero(const Vec3& v) {
  const double n = v.norm();
  return n > 0 && std::isfinite(n) ? Vec3(v / n) : Vec3::Zero();
}

// Central-difference gradient of the model field at p (step h): the surface normal direction.
Vec3 central_gradient(const ScalarField& f, const Vec3& p, double h) {
  Vec3 gr;
  for (int a = 0; a < 3; ++a) {
    Vec3 pa = p, pb = p;
    pa[a] += h;
    pb[a] -= h;
    gr[a] = (f(pa) - f(pb)) / (2 * h);
  }
  return gr;
}

/// Runs `per_slab(k, out)` for every k-slab in parallel and concatenates the outputs in k order.
template <class F>
SingularSamples gather_slabs(int nk, F per_slab) {
  std::vector<SingularSamples> slabs(nk);
  tbb::parallel_for(tbb::blocked_range<int>(0, nk), [&](const tbb::blocked_range<int>& r) {
    for (int k = r.begin(); k < r.end(); ++k) per_slab(k, slabs[k]);
  });
  SingularSamples all;
  std::size_t total = 0;
  for (const auto& s : slabs) total += s.points.size();
  all.points.reserve(total);
  all.normals.reserve(total);
  for (const auto& s : slabs) {
    all.points.insert(all.points.end(), s.points.begin(), s.points.end());
    all.normals.insert(all.normals.end(), s.normals.begin(), s.normals.end());
    all.edges += s.edges;
  }
  return all;
}

}  // namespace

double brent_root(const std::function<double(double)>& f, double a, double b, double fa, double fb, double xtol,
                  int max_iter) {
  if (fa == 0) return a;
  if (fb == 0) return b;
  double c = b, fc = fb, d = b - a, e = d;
  const double eps = std::numeric_limits<double>::epsilon();
  for (int it = 0; it < max_iter; ++it) {
    if ((fb > 0 && fc > 0) || (fb < 0 && fc < 0)) {
      c = a;
      fc = fa;
      e = d = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol1 = 2 * eps * std::abs(b) + 0.5 * xtol;
    const double xm = 0.5 * (c - b);
    if (std::abs(xm) <= tol1 || fb == 0) return b;
    if (std::abs(e) >= tol1 && std::abs(fa) > std::abs(fb)) {
      const double s = fb / fa;
      double p, q;
      if (a == c) {
        p = 2 * xm * s;
        q = 1 - s;
      } else {
        const double qq = fa / fc, r = fb / fc;
        p = s * (2 * xm * qq * (qq - r) - (b - a) * (r - 1));
        q = (qq - 1) * (r - 1) * (s - 1);
      }
      if (p > 0) q = -q;
      p = std::abs(p);
      const double min1 = 3 * xm * q - std::abs(tol1 * q), min2 = std::abs(e * q);
      if (2 * p < std::min(min1, min2)) {
        e = d;
        d = p / q;
      } else {
        d = xm;
        e = d;
      }
    } else {
      d = xm;
      e = d;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol1 ? d : std::copysign(tol1, xm);
    fb = f(b);
    if (std::isnan(fb)) return kNaN;
  }
  return b;
}

SingularSamples zero_crossings(const GridField& grid, const ScalarField* exact, const CrossingOptions& o) {
  const SweepBox& box = grid.box;
  const GridView v{grid};
  const double h_normal = o.normal_step_rel * box.step.minCoeff();
  auto slab = [&](int k, SingularSamples& out) {
    for (int j = 0; j < box.n[1]; ++j)
      for (int i = 0; i < box.n[0]; ++i) {
        const Eigen::Vector3i c(i, j, k);
        const double f0 = v.at(i, j, k);
        if (!std::isfinite(f0)) continue;
        for (int d = 0; d < 3; ++d) {
          const double f1 = v.along(c, d, 1);
          if (!std::isfinite(f1)) continue;
          ++out.edges;
          if ((f0 > 0) == (f1 > 0)) continue;
          Eigen::Vector3i c1 = c;
          c1[d] += 1;
          const Vec3 p0 = node_of(box, c), p1 = node_of(box, c1);
          double t = f0 / (f0 - f1);  // linear guess
          bool polished = false;
          if (exact) {
            auto fe = [&](double s) { return (*exact)(p0 + s * (p1 - p0)); };
            const double e0 = fe(0.0), e1 = fe(1.0);
            // The model decides: a sign change of rounded map values that the model does not confirm
            // is no crossing.
            if (std::isfinite(e0) && std::isfinite(e1) && (e0 > 0) == (e1 > 0)) continue;
            if (std::isfinite(e0) && std::isfinite(e1)) {
              const double te = brent_root(fe, 0.0, 1.0, e0, e1, o.xtol_rel);
              if (std::isfinite(te)) {
                t = te;
                polished = true;
              }
            }
          }
          if (!polished) {
            // Higher-order polish from the neighbours on the edge's line, used only where they are of the
            // size a smooth field has there (|f(−1)|, |f(2)| <= 8 max(|f0|, |f1|)); a field that blows up
            // nearby (det L ∝ (Z1 Z2 Z3)⁻³ next to the points' plane) falls back to a quadratic or linear.
            const double fm = v.along(c, d, -1), f2 = v.along(c, d, 2);
            const double lim = 8 * std::max(std::abs(f0), std::abs(f1));
            const bool okm = std::isfinite(fm) && std::abs(fm) <= lim, ok2 = std::isfinite(f2) && std::abs(f2) <= lim;
            std::function<double(double)> P;
            if (okm && ok2) {  // Lagrange cubic through t = −1, 0, 1, 2
              P = [=](double s) {
                return -fm * s * (s - 1) * (s - 2) / 6 + f0 * (s + 1) * (s - 1) * (s - 2) / 2 -
                       f1 * (s + 1) * s * (s - 2) / 2 + f2 * (s + 1) * s * (s - 1) / 6;
              };
            } else if (okm) {  // quadratic through t = −1, 0, 1
              P = [=](double s) { return fm * s * (s - 1) / 2 - f0 * (s + 1) * (s - 1) + f1 * (s + 1) * s / 2; };
            } else if (ok2) {  // quadratic through t = 0, 1, 2
              P = [=](double s) { return f0 * (s - 1) * (s - 2) / 2 - f1 * s * (s - 2) + f2 * s * (s - 1) / 2; };
            }
            if (P) {
              const double tc = brent_root(P, 0.0, 1.0, f0, f1, o.xtol_rel);
              if (std::isfinite(tc)) t = tc;
            }
          }
          const Vec3 p = p0 + t * (p1 - p0);
          Vec3 n;
          if (exact && polished) {
            n = unit_or_zero(central_gradient(*exact, p, h_normal));
          } else {
            n = unit_or_zero(box.w_R_b * ((1 - t) * v.gradient(c) + t * v.gradient(c1)));
          }
          out.points.push_back(p);
          out.normals.push_back(n);
        }
      }
  };
  SingularSamples s = gather_slabs(box.n[2], slab);
  s.method = exact ? "zero_crossing_brent" : "zero_crossing_cubic";
  return s;
}

SingularSamples sigma_min_valleys(const GridField& sm, double zero_tol) {
  const SweepBox& box = sm.box;
  const GridView v{sm};
  auto slab = [&](int k, SingularSamples& out) {
    for (int j = 0; j < box.n[1]; ++j)
      for (int i = 0; i < box.n[0]; ++i) {
        const Eigen::Vector3i c(i, j, k);
        const double f0 = v.at(i, j, k);
        if (!std::isfinite(f0)) continue;
        for (int d = 0; d < 3; ++d) {
          const double fm2 = v.along(c, d, -2), fm1 = v.along(c, d, -1), fp1 = v.along(c, d, 1),
                       fp2 = v.along(c, d, 2);
          if (!(std::isfinite(fm2) && std::isfinite(fm1) && std::isfinite(fp1) && std::isfinite(fp2))) continue;
          ++out.edges;
          if (!(f0 <= fm1 && f0 < fp1)) continue;
          const double sl = fm1 - fm2, sr = fp2 - fp1;
          if (!(sl < 0 && sr > 0)) continue;
          double t = (fp1 - fm1 - sl - sr) / (sl - sr);
          if (!(t >= -1 && t <= 1)) continue;
          const double val = fm1 + sl * (t + 1);
          if (!(std::abs(val) <= zero_tol * std::max(fm2, fp2))) continue;
          // Unfold |d| into a signed, smooth function: flip the sign past the crossing, under both
          // hypotheses (crossing in [i−1, i] or in [i, i+1]); the smoother one (smaller 4th difference)
          // wins, and the root of the cubic through the four nodes around its bracket is the sample.
          const double f5[5] = {fm2, fm1, f0, fp1, fp2};
          double sa[5], sb[5];
          for (int q = 0; q < 5; ++q) {
            sa[q] = q >= 2 ? f5[q] : -f5[q];
            sb[q] = q >= 3 ? f5[q] : -f5[q];
          }
          auto d4 = [](const double* s5) { return std::abs(s5[0] - 4 * s5[1] + 6 * s5[2] - 4 * s5[3] + s5[4]); };
          const bool in_left = d4(sa) < d4(sb);
          const double* s5 = in_left ? sa : sb;
          const int base = in_left ? 0 : 1;  // cubic through s5[base .. base+3], bracket [base+1, base+2]
          auto P = [&](double x) {           // x: offset from node base+1
            const double y0 = s5[base], y1 = s5[base + 1], y2 = s5[base + 2], y3 = s5[base + 3];
            return -y0 * x * (x - 1) * (x - 2) / 6 + y1 * (x + 1) * (x - 1) * (x - 2) / 2 -
                   y2 * (x + 1) * x * (x - 2) / 2 + y3 * (x + 1) * x * (x - 1) / 6;
          };
          const double xr = brent_root(P, 0.0, 1.0, s5[base + 1], s5[base + 2], 1e-12);
          if (std::isfinite(xr)) t = (base - 1) + xr;  // offset from node i
          Eigen::Vector3i cm = c, cp = c;
          cm[d] -= 1;
          cp[d] += 1;
          Vec3 b = Vec3::Zero();
          b[d] = t * box.step[d];
          out.points.push_back(node_of(box, c) + box.w_R_b * b);
          out.normals.push_back(unit_or_zero(box.w_R_b * (v.gradient(cp) - v.gradient(cm))));
        }
      }
  };
  SingularSamples s = gather_slabs(box.n[2], slab);
  s.method = "sigma_min_valley";
  return s;
}

SingularSamples sigma_min_threshold(const PointCloud& cloud, int f, double threshold) {
  SingularSamples s;
  s.method = "sigma_min_threshold";
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const double v = cloud.field(i, static_cast<std::size_t>(f));
    if (std::isfinite(v) && v <= threshold)
      s.points.emplace_back(cloud.xyz[3 * i], cloud.xyz[3 * i + 1], cloud.xyz[3 * i + 2]);
  }
  s.edges = cloud.size();
  return s;
}

SingularSamples scattered_crossings(const Points3& pts, const std::vector<double>& v, const ScalarField* exact, int k) {
  SingularSamples s;
  s.method = exact ? "scattered_crossing_brent" : "scattered_crossing_linear";
  const auto pairs = sign_change_pairs(pts, v, k);
  s.edges = pairs.size();
  for (const auto& [i, j] : pairs) {
    const Vec3 p0 = pts[static_cast<std::size_t>(i)], p1 = pts[static_cast<std::size_t>(j)];
    const double f0 = v[static_cast<std::size_t>(i)], f1 = v[static_cast<std::size_t>(j)];
    double t = f0 / (f0 - f1);
    Vec3 n = Vec3::Zero();
    bool polished = false;
    if (exact) {
      auto fe = [&](double a) { return (*exact)(p0 + a * (p1 - p0)); };
      const double e0 = fe(0.0), e1 = fe(1.0);
      if (std::isfinite(e0) && std::isfinite(e1) && (e0 > 0) == (e1 > 0)) continue;  // the model decides
      if (std::isfinite(e0) && std::isfinite(e1)) {
        const double te = brent_root(fe, 0.0, 1.0, e0, e1, 1e-12);
        if (std::isfinite(te)) {
          t = te;
          polished = true;
        }
      }
    }
    const Vec3 p = p0 + t * (p1 - p0);
    if (polished) {
      const double h = 1e-3 * (p1 - p0).norm();
      n = unit_or_zero(central_gradient(*exact, p, h));
    }
    s.points.push_back(p);
    if (exact) s.normals.push_back(n);
  }
  return s;
}

GridField grid_from_cloud(const PointCloud& cloud, int field, const std::string& source) {
  const std::size_t N = cloud.size();
  if (N < 8) throw InputError(source, 0, "", "a grid needs at least 2×2×2 samples, got " + std::to_string(N));
  GridField g;
  std::vector<double> first(3), step(3);
  for (int a = 0; a < 3; ++a) {
    std::vector<float> vals(N);
    for (std::size_t i = 0; i < N; ++i) vals[i] = cloud.xyz[3 * i + a];
    std::sort(vals.begin(), vals.end());
    vals.erase(std::unique(vals.begin(), vals.end()), vals.end());
    const double lo = vals.front(), hi = vals.back();
    const double tol = std::max(1e-5 * (hi - lo), 8 * std::numeric_limits<float>::epsilon() * std::max(std::abs(lo), std::abs(hi)));
    std::vector<double> cl;  // cluster means
    double sum = 0;
    int cnt = 0;
    double start = vals.front();
    for (float fv : vals) {
      if (fv - start > tol) {
        cl.push_back(sum / cnt);
        sum = 0;
        cnt = 0;
        start = fv;
      }
      sum += fv;
      ++cnt;
    }
    cl.push_back(sum / cnt);
    const int m = static_cast<int>(cl.size());
    if (m < 2) throw InputError(source, 0, std::string(1, "xyz"[a]), "all samples share one coordinate: not a 3D grid");
    if (static_cast<double>(m) * 1.0 > static_cast<double>(N))
      throw InputError(source, 0, std::string(1, "xyz"[a]), "the samples are not on a regular grid (" + std::to_string(m) + " distinct values for " + std::to_string(N) + " samples)");
    first[a] = cl.front();
    step[a] = (cl.back() - cl.front()) / (m - 1);
    for (int q = 0; q < m; ++q)
      if (std::abs(cl[q] - (first[a] + q * step[a])) > 0.02 * step[a])
        throw InputError(source, 0, std::string(1, "xyz"[a]),
                         "the samples' coordinates are not uniformly spaced: not a regular grid");
    g.box.n[a] = m;
  }
  const double nodes = static_cast<double>(g.box.n[0]) * g.box.n[1] * g.box.n[2];
  if (nodes > 8.0 * static_cast<double>(N) + 64)
    throw InputError(source, 0, "", "the samples are not on a regular grid (" + std::to_string(static_cast<long long>(nodes)) +
                                        " grid nodes for " + std::to_string(N) + " samples)");
  g.box.origin = Vec3(first[0], first[1], first[2]);
  g.box.step = Vec3(step[0], step[1], step[2]);
  g.value.assign(g.box.size(), kNaN);
  for (std::size_t p = 0; p < N; ++p) {
    int idx[3];
    for (int a = 0; a < 3; ++a) idx[a] = static_cast<int>(std::lround((cloud.xyz[3 * p + a] - first[a]) / step[a]));
    g.value[g.box.index(idx[0], idx[1], idx[2])] = cloud.field(p, static_cast<std::size_t>(field));
  }
  return g;
}

}  // namespace vsing::reconstruct
