// Reconstruction benchmarks: end to end from a 10⁶-sample map (in memory and from a binary PCD file), and
// from the points alone (on-the-fly sampling of g).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "vsing/reconstruct/isolated.h"
#include "vsing/reconstruct/reconstruct.h"
#include "vsing/singular/singular_set.h"

namespace {

using namespace vsing;
using namespace vsing::reconstruct;
using namespace vsing::singular;

const Points3 kPoints = {Vec3(0.10, 0.00, 0.0), Vec3(-0.05, 0.08, 0.0), Vec3(-0.07, -0.06, 0.0)};

/// A map of 100³ = 10⁶ samples on a world grid around the default scene, with the signed field g.
const PointCloud& million_map() {
  static const PointCloud c = [] {
    AutoBoxOptions o;
    o.frame = BoxFrame::World;
    o.cells = 99;
    SweepBox b = auto_box(kPoints, o);
    b.n = Eigen::Vector3i(100, 100, 100);  // exactly 10⁶ nodes
    b.step = Vec3(b.step[0], b.step[1], (o.h_max - o.h_min) * 0.0958886 / 99);
    const GridField g = sample_signed_field(kPoints, b);
    PointCloud cloud;
    cloud.field_names = {"g"};
    cloud.reserve(b.size());
    for (int k = 0; k < b.n[2]; ++k)
      for (int j = 0; j < b.n[1]; ++j)
        for (int i = 0; i < b.n[0]; ++i) cloud.add(b.node(i, j, k), &g.value[b.index(i, j, k)]);
    return cloud;
  }();
  return c;
}

void report(benchmark::State& st, const Reconstruction& r) {
  st.counters["samples"] = static_cast<double>(r.samples.size());
  if (r.analytic && r.polished.found)
    st.counters["radius_rel_err"] = std::abs(r.polished.cylinder.radius - r.analytic->radius) / r.analytic->radius;
}

void BM_ReconstructMap1M_InMemory(benchmark::State& st) {
  const PointCloud& c = million_map();
  Reconstruction r;
  for (auto _ : st) {
    r = reconstruct_from_cloud(c, "bench", std::nullopt, ReconstructOptions{});
    benchmark::DoNotOptimize(r.samples.points.data());  // (not a double lvalue: "+r" would corrupt it)
  }
  r.analytic = singularity_cylinder(kPoints);
  report(st, r);
}
BENCHMARK(BM_ReconstructMap1M_InMemory)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReconstructMap1M_WithModel(benchmark::State& st) {
  const PointCloud& c = million_map();
  Reconstruction r;
  for (auto _ : st) {
    r = reconstruct_from_cloud(c, "bench", kPoints, ReconstructOptions{});
    benchmark::DoNotOptimize(r.samples.points.data());  // (not a double lvalue: "+r" would corrupt it)
  }
  report(st, r);
}
BENCHMARK(BM_ReconstructMap1M_WithModel)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReconstructMap1M_FromPcdFile(benchmark::State& st) {
  const auto file = std::filesystem::temp_directory_path() / "vsing_bench_map_1M.pcd";
  write_pcd(file, million_map());
  Reconstruction r;
  for (auto _ : st) {
    r = reconstruct_from_cloud(read_sample_cloud(file), file.string(), std::nullopt, ReconstructOptions{});
    benchmark::DoNotOptimize(r.samples.points.data());  // (not a double lvalue: "+r" would corrupt it)
  }
  std::filesystem::remove(file);
  r.analytic = singularity_cylinder(kPoints);
  report(st, r);
}
BENCHMARK(BM_ReconstructMap1M_FromPcdFile)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReconstructFromPoints(benchmark::State& st) {
  ReconstructOptions o;
  o.box.cells = static_cast<int>(st.range(0));
  Reconstruction r;
  for (auto _ : st) {
    r = reconstruct_from_points(kPoints, o);
    benchmark::DoNotOptimize(r.samples.points.data());  // (not a double lvalue: "+r" would corrupt it)
  }
  report(st, r);
  st.counters["nodes"] = static_cast<double>(r.box.size());
}
BENCHMARK(BM_ReconstructFromPoints)->Arg(32)->Arg(48)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime();


/// Baseline: the numeric search it replaces for n >= 4 (grid local minima of σ_min/σ_max, BOBYQA polish) on
/// a 32-cell automatic box, which sees only its box.
void BM_SingularSetBaselineGridSearch(benchmark::State& st) {
  const Points3 p = study_object(1, 0, "uniform");
  AutoBoxOptions o;
  o.cells = 32;
  const SweepBox box = auto_box_any(p, o);
  for (auto _ : st) {
    const IsolatedReport r = find_isolated_singularities(p, box);
    benchmark::DoNotOptimize(r.minima.data());
  }
}
BENCHMARK(BM_SingularSetBaselineGridSearch)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
