// Cost per pose of the core: build L for three points and compute every metric; plus the references the
// issue quotes (Eigen's JacobiSVD and SelfAdjointEigenSolver on 6×6), and the metric gradient.
#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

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
