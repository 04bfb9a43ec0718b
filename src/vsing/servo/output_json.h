// The JSON of a servo run: the summary, the resolved controller, the events and an experiment's
// summary.json, written from the typed results of output.h and config.h; only this servo header names
// nlohmann (its forward declaration).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "vsing/servo/output.h"

namespace vsing::servo {

/// The summary's numbers (converged, final error, crossings, min |distance|, min σ_min, peaks, solution, ...).
nlohmann::json summary_json(const Summary& s);
/// The controller, resolved (every option).
nlohmann::json controller_json(const ControllerConfig& c);
/// Events as a JSON array.
nlohmann::json events_json(const Trajectory& tr);
/// The report as summary.json: experiment, description, controller, sim, summary, events and, with the
/// variants, variants (one object per row), variants_avoiding, variants_succeeding.
nlohmann::json experiment_json(const ExperimentReport& r);

}  // namespace vsing::servo
