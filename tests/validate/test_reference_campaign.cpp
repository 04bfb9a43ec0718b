// A campaign with a grid (tests/reference/reference_campaign.yaml) against the independent reference
// (tests/reference/make_campaign_golden.py, numpy, nothing of vsing; data/golden/campaign_outcomes.csv): per run,
// the same steps, convergence, outcome (desired / other P3P solution / not converged) and crossings; the
// distance, σ_min and peaks to 1e-9 (the records hold no final pose; servo_outcomes.csv checks it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "vsing/io/csv.h"
#include "vsing/config/scenario.h"
#include "vsing/validate/campaign.h"
#include "vsing/validate/engine.h"
#include "support/test_paths.h"

using namespace vsing;
using namespace vsing::validate;

namespace {
// The campaign controller of a golden row: the kind, and for eq. 19 cells the grid's metric and weight.
int controller_of(const Campaign& c, const CsvTable& g, std::size_t r) {
  const std::string name = g.cell(r, static_cast<std::size_t>(g.require("controller")));
  const std::string metric = g.cell(r, static_cast<std::size_t>(g.require("metric")));
  for (std::size_t k = 0; k < c.controllers.size(); ++k) {
    const NamedController& nc = c.controllers[k];
    if (nc.name.rfind(name, 0) != 0) continue;
    const auto& av = nc.config.active_vision;
    if (metric.empty()) {
      if (!av.enabled && nc.name == name) return static_cast<int>(k);
      continue;
    }
    if (av.enabled && to_string(av.spec.metric.kind) == metric &&
        av.weight == g.number(r, g.require("weight")))
      return static_cast<int>(k);
  }
  return -1;
}
}  // namespace

TEST(ReferenceCampaign, OutcomesAndCrossingsOfEveryRunMatchTheIndependentReference) {
  const Scenario sc = load_scenario(std::string(VSING_TESTS_DIR) + "/reference/reference_campaign.yaml");
  const Campaign c = parse_campaign(sc);
  const CsvTable g = CsvTable::read(std::string(VSING_TEST_DATA_DIR) + "/golden/campaign_outcomes.csv");
  ASSERT_EQ(c.count, 6);
  ASSERT_EQ(static_cast<long>(g.rows()), c.runs());  // classical, eq7 and the 2 x 2 grid, 6 starts each
  EngineOptions o;
  o.threads = 2;
  o.progress = false;
  const EngineResult res = run_campaign(c, o);
  ASSERT_TRUE(res.complete);
  int other = 0, desired = 0, crossing_runs = 0;
  double worst_d = 0, worst_rel = 0;
  for (std::size_t r = 0; r < g.rows(); ++r) {
    const int k = controller_of(c, g, r);
    ASSERT_GE(k, 0) << "golden row " << r + 1 << " has no controller in the campaign";
    const long run = static_cast<long>(g.number(r, g.require("run")));
    const RunRecord& rec = res.records.at(static_cast<std::size_t>(k * c.count + run));
    SCOPED_TRACE(c.controllers[static_cast<std::size_t>(k)].name + " run " + std::to_string(run));
    EXPECT_EQ(rec.steps, static_cast<int>(g.number(r, g.require("steps"))));
    EXPECT_EQ(rec.converged, g.number(r, g.require("converged")) != 0);
    EXPECT_EQ(to_string(rec.outcome), g.cell(r, static_cast<std::size_t>(g.require("outcome"))));
    EXPECT_EQ(rec.crossings, static_cast<int>(g.number(r, g.require("crossings"))));
    const double d = g.number(r, g.require("min_abs_distance"));
    EXPECT_NEAR(rec.min_abs_distance, d, 1e-9);
    worst_d = std::max(worst_d, std::abs(rec.min_abs_distance - d));
    // Near the cylinder sigma_min is linear in the distance d (docs: slope 1.000) and |v_classical| ~ 1/sigma_min:
    // a centre within 1e-9 m of the reference's moves them by up to 1e-9 / d relative (classical run 4, which
    // crosses 7 times, passes d = 0.0039 m: 5e-8 measured).
    const double rel = 1e-8 + 1e-9 / std::max(d, 1e-6);
    const double smin = g.number(r, g.require("min_sigma_min"));
    EXPECT_NEAR(rec.min_sigma_min, smin, rel * smin);
    const double pv = g.number(r, g.require("peak_v"));
    EXPECT_NEAR(rec.peak_v, pv, rel * std::max(1.0, pv));
    const double pvc = g.number(r, g.require("peak_v_classical"));
    EXPECT_NEAR(rec.peak_v_classical, pvc, rel * pvc);
    worst_rel = std::max({worst_rel, std::abs(rec.min_sigma_min - smin) / smin, std::abs(rec.peak_v - pv) / std::max(1.0, pv),
                          std::abs(rec.peak_v_classical - pvc) / pvc});
    other += rec.outcome == Outcome::OtherSolution;
    desired += rec.outcome == Outcome::Desired;
    crossing_runs += rec.crossings > 0;
  }
  // The campaign exercises every outcome the comparison can tell apart (counts from the golden).
  EXPECT_GE(other, 2);
  EXPECT_GE(desired, 20);
  EXPECT_GE(crossing_runs, 5);
  std::printf("reference campaign: %zu runs, max |d_min - ref| %.2e m, sigma_min / peaks %.2e relative\n", g.rows(),
              worst_d, worst_rel);
}
