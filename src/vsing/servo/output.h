// Files of a servo run: the per-step CSV, the trajectory as a point cloud (PLY/PCD) and as a TUM file, and
// the typed report of an experiment (its JSON is in output_json.h). All atomic.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vsing/export/point_cloud.h"
#include "vsing/servo/config.h"

namespace vsing::servo {

/// Header: t, cx, cy, cz, qw, qx, qy, qz, x1, y1, ..., e_x1, ..., e_norm, vx..wz, vc_x..vc_wz, vc_norm, v_norm,
/// sigma_min, det_L, trace_F, det_F, lambda_min_F, cyl_distance, av_metric, av_weight, solve_status.
void write_steps_csv(const std::filesystem::path& file, const Trajectory& tr);
/// TUM trajectory format: `t tx ty tz qx qy qz qw` (camera centre, w_R_c quaternion).
void write_tum(const std::filesystem::path& file, const Trajectory& tr);
/// Camera centres with fields t, e_norm, v_norm, vc_norm, sigma_min, trace_F, det_F, lambda_min_F, cyl_distance.
PointCloud trajectory_cloud(const Trajectory& tr);

/// One row of an experiment's active-vision variants table.
struct VariantRow {
  std::string variant;  ///< "<metric>/<derivative>/<normalization>"
  ActiveVisionSpec spec;
  Summary summary;
};

/// What `vsing servo` reports for one experiment (its summary.json, written by output_json.h): the experiment, the resolved
/// controller and simulation settings, the run's summary and events, and the variants table when run.
struct ExperimentReport {
  std::string experiment, description;
  ControllerConfig controller;
  SimConfig sim;  ///< dt, duration, convergence threshold, noise (the points and poses are in scene.json)
  Summary summary;
  std::vector<Event> events;
  std::optional<std::vector<VariantRow>> variants;
  int variants_avoiding() const;    ///< variants that avoid the singular set (Summary::avoids_singular_set)
  int variants_succeeding() const;  ///< variants that avoid and reach the desired pose
};


}  // namespace vsing::servo
