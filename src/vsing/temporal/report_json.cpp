// The JSON of a temporal analysis's summary.
#include "vsing/temporal/report_json.h"

#include <nlohmann/json.hpp>

namespace vsing::temporal {

namespace {
nlohmann::json extremes_json(const CovExtremes& e) {
  nlohmann::json j;
  j["infinite_steps"] = e.infinite_steps;
  if (e.max_trace) j["max_trace"] = *e.max_trace;
  if (e.max_trace_t) j["max_trace_t"] = *e.max_trace_t;
  j["max_lambda_max_finite"] = e.max_lambda_max_finite;
  return j;
}
}  // namespace

nlohmann::json to_json(const TemporalSummary& s) {
  nlohmann::json j;
  j["steps"] = s.steps;
  j["prior"] = to_string(s.prior);
  j["process_noise"] = {{"translation", s.q_trans}, {"rotation", s.q_rot}};
  j["sigma"] = s.sigma;
  j["window_steps"] = s.window_steps;
  j["factor_nonzeros"] = s.factor_nonzeros;
  nlohmann::json cr = nlohmann::json::array();
  for (const CrossingSummary& k : s.crossings) {
    nlohmann::json c;
    c["step"] = k.step;
    c["t"] = k.t;
    c["single_trace"] = k.single_trace;
    c["batch_trace"] = k.batch_trace;
    c["filter_trace"] = k.filter_trace;
    c["window_trace"] = k.window_trace;
    cr.push_back(c);
  }
  j["crossings"] = cr;
  j["single"] = extremes_json(s.single);
  j["batch"] = extremes_json(s.batch);
  j["filter"] = extremes_json(s.filter);
  j["window"] = extremes_json(s.window);
  j["max_single_over_batch_trace_finite"] = s.max_single_over_batch_trace_finite;
  if (const auto& mc = s.monte_carlo) {
    nlohmann::json m;
    m["runs"] = mc->runs;
    m["failed"] = mc->failed;
    m["seed"] = mc->seed;
    m["exclusion_distance"] = mc->exclusion_distance;
    if (mc->mean_trace_ratio_away) m["mean_trace_ratio_away"] = *mc->mean_trace_ratio_away;
    if (mc->mean_trace_ratio_near) m["mean_trace_ratio_near"] = *mc->mean_trace_ratio_near;
    m["steps_away"] = mc->steps_away;
    m["steps_near"] = mc->steps_near;
    j["monte_carlo"] = m;
  }
  j["seconds"] = {{"assemble", s.seconds_assemble}, {"factorize", s.seconds_factor},
                  {"marginals", s.seconds_marginals}, {"causal", s.seconds_causal}, {"monte_carlo", s.seconds_mc}};
  return j;
}

}  // namespace vsing::temporal
