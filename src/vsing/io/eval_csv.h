// The table `vsing eval` writes: one row per pose, in input order, numbers with 17 significant digits.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "vsing/core/evaluate.h"
#include "vsing/core/pose.h"

namespace vsing {

/// Column names for n points: [id,] x1,y1,…, Z1…, sigma_1…sigma_6, rank, cond, det_L, trace_F, det_F,
/// logdet_F, lambda_min_F, lambda_max_F, [cyl_distance,] valid, reason
/// (empty when valid, else behind_camera or non_finite).
std::vector<std::string> eval_columns(int n, bool with_id, bool with_cylinder);

/// One CSV row (no newline); numeric cells are "nan" when !ev.valid.
std::string eval_row(const PoseEvaluation& ev, int n, const std::string* id, bool with_cylinder);

/// Evaluates every pose and writes the table atomically. Returns the evaluations.
std::vector<PoseEvaluation> write_eval_csv(const std::filesystem::path& out, const EvalContext& ctx,
                                           const std::vector<Pose>& poses, const std::vector<std::string>* ids);

}  // namespace vsing
