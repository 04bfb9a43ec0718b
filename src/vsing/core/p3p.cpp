// P3P by scanning the depth of the first point; absolute orientation by SVD.
#include "vsing/core/p3p.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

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

namespace {
struct Branches {
  Vec3 b[3];
  double D12, D13, D23, c12, c13;
  // Residual of the (s2, s3) branch at depth d1; false when that branch does not exist there.
  bool eval(double d1, int s2, int s3, double& res, double* d = nullptr) const {
    double q2 = D12 * D12 - d1 * d1 * (1 - c12 * c12);
    double q3 = D13 * D13 - d1 * d1 * (1 - c13 * c13);
    // Rounding at d1 = d_max, where the two branches of a pair meet.
    if (q2 < 0 && q2 > -1e-12 * D12 * D12) q2 = 0;
    if (q3 < 0 && q3 > -1e-12 * D13 * D13) q3 = 0;
    if (q2 < 0 || q3 < 0) return false;
    const double d2 = d1 * c12 + (s2 ? 1 : -1) * std::sqrt(q2);
    const double d3 = d1 * c13 + (s3 ? 1 : -1) * std::sqrt(q3);
    if (d2 <= 0 || d3 <= 0) return false;
    res = (d2 * b[1] - d3 * b[2]).squaredNorm() - D23 * D23;
    if (d) {
      d[0] = d1;
      d[1] = d2;
      d[2] = d3;
    }
    return true;
  }
};
}  // namespace

std::vector<Pose> p3p_solutions(const Points3& w_points, const Eigen::VectorXd& xy, int samples) {
  Branches br;
  for (int i = 0; i < 3; ++i) br.b[i] = Vec3(xy[2 * i], xy[2 * i + 1], 1.0).normalized();
  br.D12 = (w_points[0] - w_points[1]).norm();
  br.D13 = (w_points[0] - w_points[2]).norm();
  br.D23 = (w_points[1] - w_points[2]).norm();
  br.c12 = br.b[0].dot(br.b[1]);
  br.c13 = br.b[0].dot(br.b[2]);
  const double s12 = std::sqrt(std::max(0.0, 1 - br.c12 * br.c12));
  const double s13 = std::sqrt(std::max(0.0, 1 - br.c13 * br.c13));
  double dmax = std::min(s12 > 0 ? br.D12 / s12 : 1e300, s13 > 0 ? br.D13 / s13 : 1e300);
  if (!(dmax < 1e299)) return {};
  std::vector<Pose> out;
  const Vec3 centroid = (w_points[0] + w_points[1] + w_points[2]) / 3.0;
  for (int s2 = 0; s2 < 2; ++s2)
    for (int s3 = 0; s3 < 2; ++s3) {
      double prev_d = 0, prev_r = 0;
      bool prev_ok = false;
      for (int k = 1; k <= samples; ++k) {
        // d1 = d_max (1 − (1 − t)²): uniform in √(d_max − d1), the branches' natural parameter near d_max,
        // where roots crowd (the depth of the first point is then near its largest possible value).
        const double tt = 1.0 - static_cast<double>(k) / samples;
        const double d1 = dmax * (1.0 - tt * tt);
        double r = 0;
        const bool ok = br.eval(d1, s2, s3, r);
        if (ok && prev_ok && ((r <= 0) != (prev_r <= 0))) {
          double lo = prev_d, hi = d1, rlo = prev_r;
          for (int it = 0; it < 100 && hi - lo > 1e-16 * hi; ++it) {
            const double mid = 0.5 * (lo + hi);
            double rm;
            if (!br.eval(mid, s2, s3, rm)) break;
            if ((rm <= 0) == (rlo <= 0)) {
              lo = mid;
              rlo = rm;
            } else {
              hi = mid;
            }
          }
          double d[3], rr;
          if (br.eval(0.5 * (lo + hi), s2, s3, rr, d)) {
            Points3 c_pts;
            for (int i = 0; i < 3; ++i) c_pts.push_back(d[i] * br.b[i]);
            const Pose p = absolute_orientation(c_pts, w_points);
            bool dup = false;
            for (const auto& q : out) dup = dup || (q.w_c - p.w_c).norm() < 1e-9 * (1 + p.w_c.norm());
            if (!dup) out.push_back(p);
          }
        }
        prev_ok = ok;
        prev_d = d1;
        prev_r = r;
      }
    }
  std::sort(out.begin(), out.end(), [&](const Pose& a, const Pose& b) {
    return (a.w_c - centroid).norm() < (b.w_c - centroid).norm();
  });
  return out;
}

}  // namespace vsing
