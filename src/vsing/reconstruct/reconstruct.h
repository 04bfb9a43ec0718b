// The reconstruction pipeline: singular samples → CGAL and PCL RANSAC fits → NLopt polish → comparison with
// the analytic cylinder, and the files it writes (JSON report, samples PCD/PLY/CSV, mesh PLY/OFF).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vsing/export/point_cloud.h"
#include "vsing/io/output_file.h"
#include "vsing/reconstruct/compare.h"
#include "vsing/reconstruct/cylinder_fit.h"
#include "vsing/reconstruct/options.h"
#include "vsing/reconstruct/refine.h"

namespace vsing::reconstruct {

struct Reconstruction {
  SweepBox box;
  bool box_known = true;           ///< false for scattered clouds (box = bounding box)
  SingularSamples samples;
  CylinderFit cgal, pcl, polished;
  std::optional<Cylinder> analytic;
  Points3 object_points;           ///< the scene's points when known (reported, drawn)
  std::string input;               ///< "points" or the sample file
  std::string field;               ///< field the samples came from ("g" when made on the fly)
  double seconds_sampling = 0, seconds_samples = 0, seconds_total = 0;
  /// The best available fit: the polished one, else PCL's, else CGAL's (nullptr when none was found).
  const CylinderFit* best() const;
  /// Where the fits are compared with each other and with the analytic cylinder: the box centre (world).
  Vec3 comparison_point() const;
  /// Inlier threshold of the counts in the report: ¼ of the smallest grid step (scene units).
  double inlier_threshold() const;
  /// The best fit against the analytic cylinder, when both exist.
  std::optional<CylinderComparison> best_vs_analytic() const;
};

// Every entry point runs o.check() first (InputError naming the bad option).

/// Fits and compares, from given samples. `box` bounds the samples (for the mesh and the comparison point).
Reconstruction reconstruct_from_samples(SingularSamples samples, const SweepBox& box,
                                        const std::optional<Cylinder>& analytic, const ReconstructOptions& o);

/// Three points: samples g = det(L)(Z1Z2Z3)³ on the automatic box, zero crossings polished by Brent.
/// Throws GeometryError for collinear or coincident points, or for a number of points other than three.
Reconstruction reconstruct_from_points(const Points3& pts, const ReconstructOptions& o);

/// From a point cloud (a map's samples): a signed field column (zero crossings, Brent-polished with the
/// model when `pts` holds three points, else cubic on a grid / linear between k-nearest neighbours of a
/// scattered cloud) or a σ_min column (valleys on a grid, threshold on a scattered cloud). InputError when neither column exists (naming the columns found).
Reconstruction reconstruct_from_cloud(const PointCloud& cloud, const std::string& source,
                                      const std::optional<Points3>& pts, const ReconstructOptions& o);

/// Reads a cloud for reconstruct_from_cloud: .pcd, .ply, or .csv with columns x,y,z (or cx,cy,cz) + fields.
PointCloud read_sample_cloud(const std::filesystem::path& file);

/// A map directory's sample file: among its .pcd, .ply and .csv files (that order, then by name), the first
/// whose header names a signed field (g, signed_field, det_signed, det_identity, det_L), else the first
/// naming sigma_min / sigma_6; `field` ("" = automatic) must be in the header when given. A path that is
/// a file is returned as it is. InputError naming the directory when none fits.
std::filesystem::path find_map_samples(const std::filesystem::path& dir_or_file, const std::string& field = "");

/// Writes report.json (reconstruct_json.h), samples.{pcd,ply,csv} (fields nx, ny, nz, dist_fitted, dist_analytic) and, when a
/// cylinder was found, cylinder_mesh.{ply,off}. Returns what was written (relative to dir).
std::vector<OutputFile> write_reconstruction(const Reconstruction& r, const std::filesystem::path& dir);

}  // namespace vsing::reconstruct
