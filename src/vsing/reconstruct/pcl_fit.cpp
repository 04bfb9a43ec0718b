// Everything PCL in one translation unit: SACSegmentationFromNormals with SACMODEL_CYLINDER, and
// NormalEstimation for samples without normals. PCL works in float: the samples are centred (in double)
// before the conversion so that float keeps ~1e-7 of the cylinder's size, not of its distance to the origin.
#include <pcl/ModelCoefficients.h>
#include <pcl/console/print.h>
#include <pcl/PointIndices.h>
#include <pcl/features/normal_3d.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <chrono>
#include <cmath>
#include <mutex>

#include "vsing/reconstruct/cylinder_fit.h"

namespace vsing::reconstruct {

namespace {
Vec3 mean_of(const Points3& p) {
  Vec3 m = Vec3::Zero();
  for (const Vec3& q : p) m += q;
  return p.empty() ? m : Vec3(m / static_cast<double>(p.size()));
}

pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const Points3& p, const Vec3& origin) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr c(new pcl::PointCloud<pcl::PointXYZ>);
  c->reserve(p.size());
  for (const Vec3& q : p) {
    const Vec3 d = q - origin;
    c->push_back(pcl::PointXYZ(static_cast<float>(d.x()), static_cast<float>(d.y()), static_cast<float>(d.z())));
  }
  return c;
}
// PCL's console quiet while a fit runs: on degenerate samples its cylinder model prints one
// "isSampleGood" error per rejected draw (a thousand lines for one fit); vsing reports the fit's outcome
// itself (`note`). PCL's verbosity is one global: the first of overlapping fits saves and silences it, the
// last restores it.
class QuietPcl {
 public:
  QuietPcl() {
    const std::lock_guard<std::mutex> lock(mutex());
    if (depth()++ == 0) {
      saved() = pcl::console::getVerbosityLevel();
      pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    }
  }
  ~QuietPcl() {
    const std::lock_guard<std::mutex> lock(mutex());
    if (--depth() == 0) pcl::console::setVerbosityLevel(saved());
  }
  QuietPcl(const QuietPcl&) = delete;
  QuietPcl& operator=(const QuietPcl&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static int& depth() {
    static int d = 0;
    return d;
  }
  static pcl::console::VERBOSITY_LEVEL& saved() {
    static pcl::console::VERBOSITY_LEVEL v = pcl::console::L_INFO;
    return v;
  }
};
}  // namespace

CylinderFit fit_pcl_sac(const SingularSamples& s, const RansacOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  CylinderFit fit;
  fit.method = "pcl_sac_cylinder";
  if (s.normals.size() != s.points.size() || s.size() < 10) {
    fit.note = s.size() < 10 ? "fewer than 10 samples" : "no normals";
    return fit;
  }
  const QuietPcl quiet;
  const Vec3 origin = mean_of(s.points);
  auto cloud = to_pcl(s.points, origin);
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  normals->reserve(s.size());
  for (const Vec3& n : s.normals)
    normals->push_back(pcl::Normal(static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())));
  pcl::SACSegmentationFromNormals<pcl::PointXYZ, pcl::Normal> seg(false);  // fixed seed
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_CYLINDER);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setNormalDistanceWeight(o.normal_distance_weight);
  seg.setMaxIterations(o.max_iterations);
  seg.setDistanceThreshold(o.epsilon);
  seg.setRadiusLimits(0, std::min(o.max_radius, 1e30));
  seg.setInputCloud(cloud);
  seg.setInputNormals(normals);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coef;
  seg.segment(inliers, coef);
  if (inliers.indices.empty() || coef.values.size() != 7) {
    fit.note = "SACSegmentationFromNormals found no cylinder";
  } else {
    fit.found = true;
    fit.cylinder.center = origin + Vec3(coef.values[0], coef.values[1], coef.values[2]);
    fit.cylinder.axis = Vec3(coef.values[3], coef.values[4], coef.values[5]).normalized();
    fit.cylinder.radius = coef.values[6];
    fit.inliers = inliers.indices.size();
    double ss = 0;
    for (int i : inliers.indices) {
      const double d = fit.cylinder.signed_distance(s.points[static_cast<std::size_t>(i)]);
      ss += d * d;
    }
    fit.rms = std::sqrt(ss / static_cast<double>(fit.inliers));
  }
  fit.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return fit;
}

Points3 estimate_normals_pcl(const Points3& pts, int k) {
  const QuietPcl quiet;
  Points3 out(pts.size(), Vec3::Zero());
  if (pts.size() < 3) return out;
  auto cloud = to_pcl(pts, mean_of(pts));
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  ne.setSearchMethod(tree);
  ne.setInputCloud(cloud);
  ne.setKSearch(std::min<int>(k, static_cast<int>(pts.size()) - 1));
  pcl::PointCloud<pcl::Normal> normals;
  ne.compute(normals);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& n = normals[i];
    const Vec3 v(n.normal_x, n.normal_y, n.normal_z);
    if (std::isfinite(v.squaredNorm()) && v.squaredNorm() > 0) out[i] = v.normalized();
  }
  return out;
}

std::vector<std::pair<int, int>> sign_change_pairs(const Points3& pts, const std::vector<double>& v, int k) {
  std::vector<std::pair<int, int>> out;
  if (pts.size() < 2) return out;
  auto cloud = to_pcl(pts, mean_of(pts));
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  const int kk = std::min<int>(k + 1, static_cast<int>(pts.size()));
  std::vector<int> idx(static_cast<std::size_t>(kk));
  std::vector<float> d2(static_cast<std::size_t>(kk));
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!(v[i] > 0)) continue;
    const int found = tree.nearestKSearch((*cloud)[i], kk, idx, d2);
    for (int q = 0; q < found; ++q) {
      const int j = idx[static_cast<std::size_t>(q)];
      if (j != static_cast<int>(i) && v[static_cast<std::size_t>(j)] <= 0) out.emplace_back(static_cast<int>(i), j);
    }
  }
  return out;
}

}  // namespace vsing::reconstruct
