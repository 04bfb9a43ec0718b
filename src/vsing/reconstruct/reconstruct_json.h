// The JSON of the reconstruction results (report.json of `vsing cylinder`): written from the typed
// Reconstruction and IsolatedReport at the edge; the only reconstruct header that names nlohmann (its
// forward declaration), so the library's other headers stay free of it.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "vsing/reconstruct/compare.h"
#include "vsing/reconstruct/isolated.h"
#include "vsing/reconstruct/reconstruct.h"

namespace vsing::reconstruct {

/// {axis_point: [x, y, z], axis_direction: [x, y, z], radius} (world frame, scene units).
nlohmann::json to_json(const Cylinder& c);
/// {axis_angle_deg, axis_offset, radius_error_abs, radius_error_rel}.
nlohmann::json to_json(const CylinderComparison& c);
/// report.json: input, field, object_points, box, samples, inlier_threshold, fits (cgal, pcl, polished, each
/// with its inliers and RMS over all samples and its comparison with the analytic cylinder), agreement,
/// analytic, result, seconds.
nlohmann::json to_json(const Reconstruction& r);
/// The `result` object of report.json: {fit, cylinder, vs_analytic} ({fit: "none"} when nothing was found).
nlohmann::json result_json(const Reconstruction& r);
/// report.json of a feature set with no expected cylinder: cylinder_expected (false), points, nodes,
/// grid_min_ratio, grid_argmin, singular_positions, local_minima, verdict.
nlohmann::json to_json(const IsolatedReport& r);

}  // namespace vsing::reconstruct
