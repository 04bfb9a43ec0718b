// The JSON of the singular set (singular_set.json of `vsing singular-set`, `vsing.singular_set` in Python);
// the only singular header that names nlohmann (its forward declaration).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "vsing/singular/singular_set.h"

namespace vsing::singular {

/// singular_set.json: kind, certificate, counts, and one object per centre (position, sigma_min, admissible,
/// mirror, pair, residual, certified).
nlohmann::json to_json(const SingularSet& s);

}  // namespace vsing::singular
