// The JSON of a sweep: a map's summary (<name>.summary.json) written from the typed MapSummary, and the
// scene numbers that, with the spec, determine a map's bytes; only this map header and map_spec_json.h
// name nlohmann (its forward declaration).
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <optional>

#include "vsing/map/sweep.h"

namespace vsing::map {

/// {map, samples, valid, singular, singular_threshold, min_sigma_min: {value, index, position} or null,
/// ranges: {field: [min, max]} (null for NaN), fields, outputs}. <name>.summary.json adds the spec's grid
/// and orientation and the scene.
nlohmann::json to_json(const MapSummary& s);

/// {points, information_diagonal, rank_rtol, z_min, cylinder: {centre, axis, radius} (three points),
/// camera: {fx, fy, u0, v0, width, height} (when given)}.
nlohmann::json scene_json(const EvalContext& ctx, const std::optional<Intrinsics>& camera);

}  // namespace vsing::map
