// The JSON of the singular set (singular_set.json of `vsing singular-set`, `vsing.singular_set` in Python);
// the only singular header that names nlohmann (its forward declaration).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <optional>

#include "vsing/core/camera.h"
#include "vsing/singular/near_singular.h"
#include "vsing/singular/singular_set.h"

namespace vsing::singular {

/// singular_set.json: kind, certificate, counts, and one object per centre (position, sigma_min, admissible,
/// cone_half_angle_deg, mirror, pair, residual, certified); `visibility` (counts of the admissible centres
/// within 30° / 60° cones, and with `camera` those it sees: visibility.h).
nlohmann::json to_json(const SingularSet& s, const std::optional<Intrinsics>& camera = std::nullopt);

/// The `near` object of singular_set.json: tau, counts, smallest_ratio, one object per near centre
/// (position, sigma_ratio, subset, admissible, cone_half_angle_deg, and with `camera` camera_sees_all).
nlohmann::json to_json(const NearSingularSet& s, const std::optional<Intrinsics>& camera = std::nullopt);

}  // namespace vsing::singular
