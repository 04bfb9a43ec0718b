// Temporal information at scale: N poses along the crossing line, assembly of J (6N × 6N), its CHOLMOD
// factorization, the selected inversion for the N marginal blocks, and the causal filter. Peak memory
// (VmHWM) is reported as a counter; run one benchmark per process (--benchmark_filter) to read it alone.
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

#include "vsing/temporal/causal.h"
#include "vsing/temporal/selected_inverse.h"
#include "vsing/temporal/trajectory.h"

using namespace vsing;
using namespace vsing::temporal;

namespace {

double peak_rss_mb() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

struct Scene {
  Points3 pts{Vec3(0.10, 0.00, 0.0), Vec3(-0.05, 0.08, 0.0), Vec3(-0.07, -0.06, 0.0)};
  VecX s = VecX::Constant(6, 1.0 / (1.25e-3 * 1.25e-3));
  Trajectory traj;
  explicit Scene(int n) {
    TrajectorySpec spec;
    spec.n = n;
    spec.duration = 0.01 * n;  // 100 Hz
    traj = generate_trajectory(spec, singularity_cylinder(pts), pts[0], (pts[0] + pts[1] + pts[2]) / 3.0);
  }
};

PriorOptions prior_of(int kind) {
  PriorOptions o;
  o.kind = kind == 0 ? MotionPrior::RandomWalk : MotionPrior::ConstantVelocity;
  o.q_trans = o.q_rot = 1e-3;
  return o;
}

void BM_Assemble(benchmark::State& st) {
  const Scene sc(static_cast<int>(st.range(0)));
  const PriorOptions opt = prior_of(static_cast<int>(st.range(1)));
  for (auto _ : st) {
    const auto bi = build_batch_information(sc.traj.w_T_c, sc.traj.t, sc.pts, sc.s, opt);
    const SparseMat J = assemble_lower(bi);
    benchmark::DoNotOptimize(J.nonZeros());
  }
  st.counters["steps/s"] = benchmark::Counter(static_cast<double>(st.range(0)) * st.iterations(), benchmark::Counter::kIsRate);
  st.counters["VmHWM_MB"] = peak_rss_mb();
}

void BM_Factorize(benchmark::State& st) {
  const Scene sc(static_cast<int>(st.range(0)));
  const PriorOptions opt = prior_of(static_cast<int>(st.range(1)));
  const SparseMat J = assemble_lower(build_batch_information(sc.traj.w_T_c, sc.traj.t, sc.pts, sc.s, opt));
  long nnz = 0;
  for (auto _ : st) {
    const InformationFactor f(J);
    nnz = f.factor_nonzeros();
  }
  st.counters["nnz_J"] = static_cast<double>(J.nonZeros());
  st.counters["nnz_L"] = static_cast<double>(nnz);
  st.counters["VmHWM_MB"] = peak_rss_mb();
}

void BM_Marginals(benchmark::State& st) {
  const Scene sc(static_cast<int>(st.range(0)));
  const PriorOptions opt = prior_of(static_cast<int>(st.range(1)));
  const InformationFactor f(assemble_lower(build_batch_information(sc.traj.w_T_c, sc.traj.t, sc.pts, sc.s, opt)));
  for (auto _ : st) {
    const auto blocks = f.marginal_blocks();
    benchmark::DoNotOptimize(blocks.back()(0, 0));
  }
  st.counters["VmHWM_MB"] = peak_rss_mb();
}

// The whole pipeline of priority 1-2: assembly + factorization + marginals.
void BM_Total(benchmark::State& st) {
  const Scene sc(static_cast<int>(st.range(0)));
  const PriorOptions opt = prior_of(static_cast<int>(st.range(1)));
  for (auto _ : st) {
    const auto bi = build_batch_information(sc.traj.w_T_c, sc.traj.t, sc.pts, sc.s, opt);
    const InformationFactor f(assemble_lower(bi));
    const auto blocks = f.marginal_blocks();
    benchmark::DoNotOptimize(blocks.back()(0, 0));
  }
  st.counters["VmHWM_MB"] = peak_rss_mb();
}

void BM_Filter(benchmark::State& st) {
  const Scene sc(static_cast<int>(st.range(0)));
  const PriorOptions opt = prior_of(static_cast<int>(st.range(1)));
  const auto bi = build_batch_information(sc.traj.w_T_c, sc.traj.t, sc.pts, sc.s, opt);
  for (auto _ : st) {
    const auto m = filter_marginals(bi);
    benchmark::DoNotOptimize(m.back()(0, 0));
  }
  st.counters["VmHWM_MB"] = peak_rss_mb();
}

}  // namespace

// Args: {N, prior (0 random walk, 1 constant velocity)}.
#define VSING_TEMPORAL_ARGS ->Args({1000, 0})->Args({100000, 0})->Args({100000, 1})->Unit(benchmark::kMillisecond)
BENCHMARK(BM_Assemble) VSING_TEMPORAL_ARGS;
BENCHMARK(BM_Factorize) VSING_TEMPORAL_ARGS;
BENCHMARK(BM_Marginals) VSING_TEMPORAL_ARGS;
BENCHMARK(BM_Total) VSING_TEMPORAL_ARGS;
BENCHMARK(BM_Filter) VSING_TEMPORAL_ARGS;

namespace {
// The finite-memory causal tracker: O(N·W).
void BM_Window(benchmark::State& st) {
  const Scene sc(static_cast<int>(st.range(0)));
  const PriorOptions opt = prior_of(0);
  const auto bi = build_batch_information(sc.traj.w_T_c, sc.traj.t, sc.pts, sc.s, opt);
  for (auto _ : st) {
    const auto m = window_marginals(bi, static_cast<int>(st.range(1)));
    benchmark::DoNotOptimize(m.back()(0, 0));
  }
  st.counters["VmHWM_MB"] = peak_rss_mb();
}
}  // namespace
// Args: {N, W}, random walk.
BENCHMARK(BM_Window)->Args({100000, 10})->Unit(benchmark::kMillisecond);
