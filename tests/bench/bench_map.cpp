// Throughput of singularity maps: the full per-sample field set on a look-at grid (one thread), the core
// evaluate_pose path it builds on, and the whole engine (chunk files, no final formats) with 1 and 2 threads.
// Every benchmark prints poses/s.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <random>

#include <Eigen/SVD>

#include "vsing/core/eigen6.h"
#include "vsing/core/evaluate.h"
#include "vsing/core/interaction.h"
#include "vsing/config/scenario.h"
#include "vsing/map/sample.h"
#include "vsing/map/sweep.h"

using namespace vsing;

namespace {
const char* kYaml =
    "name: bench\npoints:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n"
    "sweep:\n  maps:\n"
    "    - {name: full, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.3, 0.3], resolution: 1000}\n"
    "    - {name: key, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.3, 0.3], resolution: 1000,"
    " fields: [sigma_min, sigma_max, cond, rank, det_L, trace_F, det_F, lambda_min_F]}\n";

struct Setup {
  Scenario sc = parse_scenario(kYaml, "bench.yaml");
  std::vector<map::MapSpec> maps = map::parse_sweep_section(*sc.section("sweep"), sc);
  EvalContext ctx = make_eval_context(sc);
};
Setup& setup() {
  static Setup s;
  return s;
}

void rate(benchmark::State& st, double per_iter = 1) {
  st.counters["poses/s"] = benchmark::Counter(per_iter * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

// The core path: look_at + evaluate_pose (what `vsing eval` does per pose).
void BM_CoreLookAtEvaluatePose(benchmark::State& st) {
  Setup& s = setup();
  const auto& g = s.maps[0].grid;
  const Vec3 target = s.sc.centroid();
  std::uint64_t i = 0;
  for (auto _ : st) {
    const PoseEvaluation ev = evaluate_pose(look_at(g.position(i), target), s.ctx);
    benchmark::DoNotOptimize(ev.metrics.sigma);
    i = (i + 7919) % g.size();
  }
  rate(st);
}
BENCHMARK(BM_CoreLookAtEvaluatePose);

// The metrics alone on precomputed L's: the core's compute_metrics3 (fixed-size tridiagonal QL + LU,
// core/eigen6.h), and Eigen's JacobiSVD for scale.
struct Ls {
  std::vector<Mat6, Eigen::aligned_allocator<Mat6>> L;
  Ls() {
    Setup& s = setup();
    const auto& g = s.maps[0].grid;
    for (std::uint64_t i = 0; i < g.size(); i += 97)
      L.push_back(interaction_matrix3(observe(look_at(g.position(i), s.sc.centroid()), s.ctx.points)));
  }
};
const Ls& ls() {
  static Ls l;
  return l;
}
void BM_MetricsCoreCompute3(benchmark::State& st) {
  const auto& L = ls().L;
  const Vec6 s = Vec6::Ones();
  std::size_t k = 0;
  for (auto _ : st) benchmark::DoNotOptimize(compute_metrics3(L[k++ % L.size()], s).sigma);
  rate(st);
}
BENCHMARK(BM_MetricsCoreCompute3);
// The same metrics through the batched kernels (kLanes6 matrices per call), on each instruction set this CPU
// has: "avx512", "avx2", "generic" (set through VSING_ISA before the first call, so one process per set:
// run with --benchmark_filter=Batch and VSING_ISA=...).
void BM_MetricsCoreCompute3Batch(benchmark::State& st) {
  const auto& L = ls().L;
  std::vector<Batch6> B(L.size() / kLanes6);
  for (std::size_t i = 0; i < B.size() * kLanes6; ++i) B[i / kLanes6].set(static_cast<int>(i % kLanes6), L[i]);
  const Vec6 s = Vec6::Ones();
  Metrics m[kLanes6];
  std::size_t k = 0;
  for (auto _ : st) {
    compute_metrics3(B[k++ % B.size()], s, kDefaultRankRtol, m);
    benchmark::DoNotOptimize(m);
  }
  rate(st, kLanes6);
  st.SetLabel(eigen6_isa());
}
BENCHMARK(BM_MetricsCoreCompute3Batch);
void BM_ReferenceJacobiSvd6(benchmark::State& st) {
  const auto& L = ls().L;
  std::size_t k = 0;
  for (auto _ : st) benchmark::DoNotOptimize(Eigen::JacobiSVD<Mat6>(L[k++ % L.size()]).singularValues());
  rate(st);
}
BENCHMARK(BM_ReferenceJacobiSvd6);

// One map sample, every field (34 of them) or the key set (σ_min, σ_max, cond, rank, det L, trace,
// det F, λ_min): grid position, look-at, projection, L, metrics, det identity, quaternion.
void BM_MapSample(benchmark::State& st) {
  Setup& s = setup();
  const map::MapSpec& m = s.maps[static_cast<std::size_t>(st.range(0))];
  map::SampleEvaluator ev(m, s.ctx, std::nullopt);
  std::vector<double> out(ev.field_count());
  std::uint64_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(ev.evaluate(i, out.data()));
    i = (i + 7919) % m.grid.size();
  }
  rate(st);
}
BENCHMARK(BM_MapSample)->Arg(0)->Arg(1)->ArgName("key_fields");

// The same in blocks of 256 samples, as the sweep engine evaluates them (batched metrics): the issue's
// throughput figure is BM_MapBlock/key_fields:1.
void BM_MapBlock(benchmark::State& st) {
  Setup& s = setup();
  const map::MapSpec& m = s.maps[static_cast<std::size_t>(st.range(0))];
  map::SampleEvaluator ev(m, s.ctx, std::nullopt);
  constexpr std::size_t kBlock = 256;
  std::vector<double> out(kBlock * ev.field_count()), keys(3 * kBlock);
  std::vector<Vec3> centres(kBlock);
  std::uint64_t i = 0;
  for (auto _ : st) {
    ev.evaluate(i, kBlock, out.data(), centres.data(), keys.data());
    benchmark::DoNotOptimize(out.data());
    i = (i + 7919 * kBlock) % (m.grid.size() - kBlock);
  }
  rate(st, kBlock);
  st.SetLabel(eigen6_isa());
}
BENCHMARK(BM_MapBlock)->Arg(0)->Arg(1)->ArgName("key_fields");

// The engine end to end without the final formats: 1e6 samples in 16384-sample chunks, persisted.
void BM_SweepEngine(benchmark::State& st) {
  Setup& s = setup();
  map::MapSpec m = s.maps[1];
  const auto dir = std::filesystem::temp_directory_path() / ("vsing-bench-map-" + std::to_string(::getpid()));
  map::SweepOptions o;
  o.threads = static_cast<int>(st.range(0));
  o.pcd = o.ply = o.csv = false;
  o.progress = false;
  for (auto _ : st) {
    std::filesystem::remove_all(dir);
    benchmark::DoNotOptimize(map::run_map(m, s.ctx, std::nullopt, dir, o));
  }
  std::filesystem::remove_all(dir);
  rate(st, static_cast<double>(m.grid.size()));
}
BENCHMARK(BM_SweepEngine)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
}  // namespace
