// The JSON of a temporal analysis's summary (temporal_summary.json), written from the typed
// TemporalSummary at the edge; only this temporal header names nlohmann (its forward declaration).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "vsing/temporal/report.h"

namespace vsing::temporal {

/// temporal_summary.json: steps, prior, process_noise {translation, rotation}, sigma, window_steps,
/// factor_nonzeros, crossings [{step, t, single_trace, batch_trace, filter_trace, window_trace}], single /
/// batch / filter / window {infinite_steps, max_trace, max_trace_t, max_lambda_max_finite},
/// max_single_over_batch_trace_finite, monte_carlo (when run), seconds. Absent optionals are absent keys.
nlohmann::json to_json(const TemporalSummary& s);

}  // namespace vsing::temporal
