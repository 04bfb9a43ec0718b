// Throughput of validation campaigns: runs/s and steps/s of the engine (oneTBB over runs), for fixed-length
// runs of 1,000 steps (no early stop), with and without the trajectory cloud; and one run alone, to split
// the per-run cost (the end-of-run P3P solve in servo::simulate) from the per-step cost. Issue 23's targets:
// the bisection frontier of w_F over the 20 variants on 100 starts (data/scenarios/frontier_wF.yaml) and a
// 200-evaluation search (the trace task in the paper's ordering, data/scenarios/paper_claim.yaml), in memory.
#include <benchmark/benchmark.h>

#include "vsing/config/scenario.h"
#include "vsing/core/p3p.h"
#include "vsing/validate/bisect_frontier.h"
#include "vsing/validate/engine.h"
#include "vsing/validate/search.h"
#include "vsing/validate/campaign.h"

using namespace vsing;
using namespace vsing::validate;

namespace {
Campaign bench_campaign(long count, const std::string& controller) {
  const std::string y =
      "name: bench\npoints:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n"
      "validate:\n  seed: 1\n  count: " + std::to_string(count) +
      "\n  region: {kind: shell, distance: [0.03, 0.25], height: [0.35, 0.6]}\n"
      "  desired: {centre: [-0.28, -0.04, 0.5]}\n  dt: 0.01\n  duration: 9.99\n  block_size: 256\n  cloud_stride: 0\n"
      "  controllers:\n    - {name: c, controller: " + controller + "}\n";
  Campaign c = parse_campaign(parse_scenario(y, "bench.yaml"));
  c.sim.stop_at_convergence = false;  // exactly 1,000 steps per run (t = 0 .. 9.99)
  return c;
}
const char* kClassical = "{kind: classical}";
const char* kEq19 =
    "{visual: {weight: 1.0, gain: 1.0}, active_vision: {weight: 0.01, gain: 0.1, metric: lambda_min, derivative: full, "
    "normalization: log_rate}, position: {weight: 1.0, gain: 1.0, goal: desired}, regularization: 1.0e-4}";

void campaign(benchmark::State& state, const char* controller, bool with_cloud) {
  Campaign c = bench_campaign(state.range(0), controller);
  if (with_cloud) c.cloud_stride = 10;
  EngineOptions o;
  o.threads = static_cast<int>(state.range(1));
  o.progress = false;
  long steps = 0, runs = 0;
  for (auto _ : state) {
    const EngineResult r = run_campaign(c, o);
    steps += r.total_steps;
    runs += static_cast<long>(r.records.size());
    benchmark::DoNotOptimize(r.records.data());
  }
  state.counters["runs/s"] = benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kIsRate);
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
void BM_CampaignClassical(benchmark::State& s) { campaign(s, kClassical, false); }
void BM_CampaignEq19(benchmark::State& s) { campaign(s, kEq19, false); }
void BM_CampaignEq19Cloud(benchmark::State& s) { campaign(s, kEq19, true); }
BENCHMARK(BM_CampaignClassical)->Args({200, 1})->Args({200, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CampaignEq19)->Args({200, 1})->Args({200, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
// The target: 10,000 runs x 1,000 steps on 2 threads, one iteration (~1-2 min here).
BENCHMARK(BM_CampaignEq19)->Name("BM_Target10kRuns")->Args({10000, 2})->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_CampaignEq19Cloud)->Args({200, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

// The P3P solve that servo::simulate does once per run (the certified path: exact eliminant, Sturm).
void BM_P3PPerRun(benchmark::State& state) {
  const Points3 pts = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  const VecX xy = observe(look_at(Vec3(-0.28, -0.04, 0.5), (pts[0] + pts[1] + pts[2]) / 3.0), pts).xy;
  for (auto _ : state) benchmark::DoNotOptimize(p3p_solutions(pts, xy));
}
BENCHMARK(BM_P3PPerRun)->Unit(benchmark::kMicrosecond);

// The study's campaign (100 starts, dt 0.02, at most 1,000 steps, stopping at convergence), with `tail`.
std::string study_yaml(const std::string& tail) {
  return "name: bench\npoints:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n"
         "validate:\n  seed: 7\n  count: 100\n  region: {kind: shell, distance: [0.03, 0.25], height: [0.35, 0.6]}\n"
         "  orientation: {look_at: centroid, jitter_deg: 2.0}\n  desired: {centre: [-0.28, -0.04, 0.5]}\n"
         "  dt: 0.02\n  duration: 19.99\n  convergence_threshold: 1.0e-3\n  block_size: 200\n  cloud_stride: 0\n"
         "  bootstrap: 0\n  pose_check: {enabled: false}\n" + tail;
}

void BM_FrontierBisection20Variants(benchmark::State& state) {
  const Campaign c = parse_campaign(parse_scenario(study_yaml(
      "  frontier: {axis: active_vision.weight, search: bisect, range: [1.0e-9, 1.0], resolution_decades: 0.1}\n"
      "  controllers:\n    - {name: ref, controller: {visual: {weight: 1.0, gain: 1.0}}}\n"
      "    - name: av\n      variants: true\n      controller: {visual: {weight: 1.0, gain: 1.0}, active_vision: "
      "{weight: 1.0e-5, gain: 0.03}, position: {weight: 1.0, gain: 1.0, goal: desired}, regularization: 1.0e-4}\n"), "bench.yaml"));
  ProbeOptions o;
  o.threads = static_cast<int>(state.range(0));
  long probes = 0;
  for (auto _ : state) {
    const auto rows = bisect_frontiers(c, o);
    for (const auto& r : rows) probes += r.result.evaluations;
    benchmark::DoNotOptimize(rows.data());
  }
  state.counters["probes"] = static_cast<double>(probes) / static_cast<double>(state.iterations());
  state.counters["runs"] = 100.0 * static_cast<double>(probes) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_FrontierBisection20Variants)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

void BM_Search200(benchmark::State& state) {
  const Campaign c = parse_campaign(parse_scenario(study_yaml(
      "  controllers:\n    - {name: ref, controller: {visual: {weight: 1.0, gain: 1.0}}}\n"
      "    - name: s\n      controller: {visual: {weight: 1.0, gain: 1.0}, active_vision: {weight: 0.01, gain: 0.1, "
      "metric: trace, derivative: depth_held, normalization: proportional}, position: {weight: 0.001, gain: 1.0, goal: "
      "desired}, regularization: 1.0e-4}\n      search:\n        space: {active_vision.weight: {log: [1.0e-6, 1]}, "
      "position.weight: {log: [1.0e-6, 1]}, active_vision.gain: {log: [1.0e-2, 10]}}\n        constraints: "
      "[\"visual.weight > active_vision.weight\", \"active_vision.weight > position.weight\", \"position.weight > "
      "regularization\"]\n        subject_to: {success: 0.95}\n        budget: 200\n"), "bench.yaml"));
  ProbeOptions o;
  o.threads = static_cast<int>(state.range(0));
  long evals = 0;
  for (auto _ : state) {
    const SearchResult r = run_search(c, c.searches.at(0), o);
    evals += static_cast<long>(r.trace.size());
    benchmark::DoNotOptimize(r.trace.data());
  }
  state.counters["evaluations"] = static_cast<double>(evals) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Search200)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
}  // namespace
