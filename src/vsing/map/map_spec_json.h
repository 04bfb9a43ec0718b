// The JSON of a map spec (the `map` of <name>.parts/spec.json and the manifest's `maps`), written from
// the typed MapSpec; only this map header names nlohmann (its forward declaration).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "vsing/map/map_spec.h"

namespace vsing::map {

/// {name, grid, orientation, fields, singular_threshold, fov, chunk_size}: everything that determines the
/// bytes of a map's outputs (grid: shape, samples and its axes and ranges, or the pose file and a hash of
/// its poses; orientation: policy and its parameters, angles in radians).
nlohmann::json to_json(const MapSpec& spec);

}  // namespace vsing::map
