// The JSON files of a campaign (campaign.json, aggregate.json, frontier.json, pose_check.json,
// validate_summary.json), written from the typed campaign and results at the edge; only this validate
// header names nlohmann (its forward declaration).
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <vector>

namespace vsing::validate {

struct Campaign;
struct ControllerStats;
struct FrontierRow;
struct FrontierSpec;
struct BisectRow;
struct SearchSpec;
struct SearchResult;
struct PoseCheckSummary;
struct CampaignSummary;

/// campaign.json: the resolved campaign (count, seed, runs, region, orientation, desired pose, cylinder,
/// points, simulation settings, pose-check settings, controllers with their configs, grids, frontier spec).
nlohmann::json campaign_json(const Campaign& c);
/// aggregate.json: count, seed, bootstrap_resamples, note, controllers [per ControllerStats: rates, and
/// {value, ci95: [lo, hi]} for every estimate].
nlohmann::json aggregate_json(const Campaign& c, const std::vector<ControllerStats>& stats);
/// frontier.json: axis, min_avoidance, min_success, rows [{grid, combination, found, status, cell, success,
/// avoidance, smallest | best_cell_value, other_axes}].
nlohmann::json frontier_json(const std::vector<FrontierRow>& rows, const FrontierSpec& spec);
/// frontier.json of a bisection: axis, range, resolution_decades, min rates, rows [{grid, combination, other_axes,
/// status, below, above, evaluations, monotone, pass_monotone, avoidance_monotone, pattern, probes [{value, pass,
/// cell, runs, success, avoidance: {value, ci95}, median_min_distance, median_peak_v_classical}]}].
nlohmann::json bisect_json(const std::vector<BisectRow>& rows, const FrontierSpec& spec);
/// search.json: per search {name, space, constraints, objective, subject_to, budget, seed, algorithms, evaluations,
/// optimizer_calls, infeasible_calls, status, best {index, phase, values, rates with ci95, min |d|, peaks, meets}}.
nlohmann::json search_json(const std::vector<SearchSpec>& specs, const std::vector<SearchResult>& results);
/// pose_check.json: points, level, verdicts, verdicts_all ({consistent, above, below, undefined}), sentence,
/// criterion, verdict_words, bands [{band, points, verdicts, verdicts_all, median/min/max_trace_ratio(_all),
/// median_converged_fraction, max_other_solution_fraction}].
nlohmann::json to_json(const PoseCheckSummary& s);
/// validate_summary.json: runs, starts, controllers, steps, cloud_points, per_controller {name: {rates,
/// ci95s, median/p95 peak |v_classical|}}, grid_cells, frontier, pose_check, seconds (each when present).
nlohmann::json to_json(const CampaignSummary& s);

}  // namespace vsing::validate
