// Files of a servo run: the per-step CSV, the trajectory as a point cloud (PLY/PCD) and as a TUM file, and
// the JSON summary. All atomic.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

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
/// The summary's numbers (converged, final error, crossings, min |distance|, min σ_min, peaks, solution, ...).
nlohmann::json summary_json(const Summary& s);
/// The controller, resolved (every option).
nlohmann::json controller_json(const ControllerConfig& c);
/// Events as a JSON array.
nlohmann::json events_json(const Trajectory& tr);

}  // namespace vsing::servo
