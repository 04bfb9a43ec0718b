// Cost per pose of the core: build L for three points and compute every metric; plus the references the
// issue quotes (Eigen's JacobiSVD and SelfAdjointEigenSolver on 6×6), the 6×6 eigenvalue kernel one matrix
// at a time and batched, and the metric gradient.
#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "vsing/core/eigen6.h"
#include "vsing/core/evaluate.h"
#include "vsing/core/interaction.h"
#include "vsing/core/metric_gradient.h"

using namespace vsing;

namespace {
struct Grid {
  std::vector<Pose> poses;
  EvalContext ctx;
  Grid() {
    ctx.points = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
    ctx.s = VecX::Ones(6);
    ctx.cylinder = singularity_cylinder(ctx.points);
    for (int i = 0; i < 64; ++i)
      for (int j = 0; j < 64; ++j)
        poses.push_back(look_at(Vec3(-0.3 + 0.6 * i / 63.0, -0.3 + 0.6 * j / 63.0, 0.5), Vec3::Zero()));
  }
};
const Grid& grid() {
  static Grid g;
  return g;
}

void BM_EvaluatePose(benchmark::State& st) {
  const Grid& g = grid();
  std::size_t k = 0;
  for (auto _ : st) {
    PoseEvaluation ev = evaluate_pose(g.poses[k++ % g.poses.size()], g.ctx);
    benchmark::DoNotOptimize(ev.metrics.sigma);
  }
  st.counters["poses/s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EvaluatePose);

void BM_Metrics3Only(benchmark::State& st) {
  const Grid& g = grid();
  std::vector<Mat6, Eigen::aligned_allocator<Mat6>> Ls;
  for (const auto& p : g.poses) Ls.push_back(interaction_matrix3(observe(p, g.ctx.points)));
  const Vec6 s = Vec6::Ones();
  std::size_t k = 0;
  for (auto _ : st) {
    Metrics m = compute_metrics3(Ls[k++ % Ls.size()], s);
    benchmark::DoNotOptimize(m.sigma);
  }
  st.counters["poses/s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Metrics3Only);

void BM_ReferenceJacobiSvd(benchmark::State& st) {
  const Grid& g = grid();
  std::size_t k = 0;
  for (auto _ : st) {
    const Mat6 L = interaction_matrix3(observe(g.poses[k++ % g.poses.size()], g.ctx.points));
    Eigen::JacobiSVD<Mat6> svd(L);
    benchmark::DoNotOptimize(svd.singularValues());
  }
  st.counters["poses/s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReferenceJacobiSvd);

void BM_ReferenceSelfAdjointEigen(benchmark::State& st) {
  const Grid& g = grid();
  std::size_t k = 0;
  for (auto _ : st) {
    const Mat6 L = interaction_matrix3(observe(g.poses[k++ % g.poses.size()], g.ctx.points));
    Eigen::SelfAdjointEigenSolver<Mat6> es(L.transpose() * L);
    benchmark::DoNotOptimize(es.eigenvalues());
  }
  st.counters["poses/s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReferenceSelfAdjointEigen);

// The 6×6 eigenvalue kernel alone on Gram matrices LᵀL: one matrix, and a batch of kLanes6 (eigen6.h; the
// label says which instruction set ran). The ratio is what lockstep lanes buy.
struct Grams {
  std::vector<Mat6, Eigen::aligned_allocator<Mat6>> G;
  std::vector<Batch6> B;
  Grams() {
    const Grid& g = grid();
    for (const auto& p : g.poses) {
      const Mat6 L = interaction_matrix3(observe(p, g.ctx.points));
      G.push_back(L.transpose() * L);
    }
    B.resize(G.size() / kLanes6);
    for (std::size_t i = 0; i < B.size() * kLanes6; ++i) B[i / kLanes6].set(static_cast<int>(i % kLanes6), G[i]);
  }
};
const Grams& grams() {
  static Grams g;
  return g;
}
void BM_Eigenvalues6(benchmark::State& st) {
  const auto& G = grams().G;
  std::size_t k = 0;
  for (auto _ : st) benchmark::DoNotOptimize(symmetric_eigenvalues6(G[k++ % G.size()]));
  st.counters["matrices/s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Eigenvalues6);
void BM_Eigenvalues6Batch(benchmark::State& st) {
  const auto& B = grams().B;
  Batch6Vec ev;
  std::size_t k = 0;
  for (auto _ : st) {
    symmetric_eigenvalues6(B[k++ % B.size()], ev);
    benchmark::DoNotOptimize(ev);
  }
  st.counters["matrices/s"] =
      benchmark::Counter(static_cast<double>(st.iterations()) * kLanes6, benchmark::Counter::kIsRate);
  st.SetLabel(eigen6_isa());
}
BENCHMARK(BM_Eigenvalues6Batch);

void BM_MetricGradient(benchmark::State& st) {
  const Grid& g = grid();
  const MetricKind kind = static_cast<MetricKind>(st.range(0));
  std::size_t k = 0;
  for (auto _ : st) {
    MetricGradient mg = metric_gradient(observe(g.poses[k++ % g.poses.size()], g.ctx.points), g.ctx.s, {kind});
    benchmark::DoNotOptimize(mg.d_v_full);
  }
  st.SetLabel(to_string(kind));
}
BENCHMARK(BM_MetricGradient)->DenseRange(0, 4);
}  // namespace
