// Cylinder fits of singular samples: CGAL's Efficient_RANSAC (cgal_fit.cpp), PCL's SAC cylinder segmentation
// (pcl_fit.cpp), and the NLopt least-squares polish of the 5 cylinder parameters (refine.cpp).
#pragma once

#include <array>
#include <filesystem>
#include <string>

#include "vsing/core/cylinder.h"
#include "vsing/reconstruct/singular_samples.h"

namespace vsing::reconstruct {

struct CylinderFit {
  bool found = false;
  std::string method;
  Cylinder cylinder;
  std::size_t inliers = 0;  ///< samples the method assigned to the cylinder (|d| <= its threshold)
  double rms = 0;           ///< RMS distance of those inliers to the cylinder
  double seconds = 0;
  int shapes = 0;           ///< CGAL: cylinders detected (the largest is kept)
  int evaluations = 0;      ///< NLopt: objective evaluations
  std::string note;         ///< why nothing was found, or what was special
};

struct RansacOptions {
  double epsilon = 1e-3;            ///< inlier distance threshold (scene units)
  double cluster_epsilon = 1e-2;    ///< CGAL: connectivity distance of a shape's points (≥ sample spacing)
  double normal_threshold_deg = 20; ///< max angle between a sample normal and the shape normal
  double probability = 0.01;        ///< CGAL: probability of missing the largest shape
  std::size_t min_points = 0;       ///< CGAL: smallest shape (0: 10 % of the samples)
  double max_radius = 1e30;         ///< PCL radius limits [0, max_radius]
  double normal_distance_weight = 0.1; ///< PCL
  int max_iterations = 2000;        ///< PCL
  unsigned seed = 1;                ///< CGAL's default random is reseeded with this before detect()
};

/// CGAL Shape_detection::Efficient_RANSAC with the Cylinder shape; needs normals.
CylinderFit fit_cgal_ransac(const SingularSamples& s, const RansacOptions& o);

/// PCL SACSegmentationFromNormals with SACMODEL_CYLINDER (RANSAC, fixed seed 12345, coefficient refinement).
CylinderFit fit_pcl_sac(const SingularSamples& s, const RansacOptions& o);

/// Unit normals by PCL's NormalEstimation (k nearest neighbours, oriented away from `viewpoint`'s side
/// arbitrarily): for samples that carry none (σ_min threshold clouds).
Points3 estimate_normals_pcl(const Points3& pts, int k);

/// A triangle mesh (indices into vertices).
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> faces;
};

/// The cylinder surface clipped to the box: `segments` facets around, triangles cut by the box's six planes.
TriangleMesh cylinder_mesh_in_box(const Cylinder& c, const SweepBox& box, int segments = 128);

/// Writes the mesh through CGAL::Surface_mesh as PLY (ASCII) and OFF, atomically.
void write_mesh_ply_off(const TriangleMesh& m, const std::filesystem::path& ply, const std::filesystem::path& off);

}  // namespace vsing::reconstruct
