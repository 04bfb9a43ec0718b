// The singular room's costs: the exact set of one four-point object, and the near-singular search of six
// points (issue 30's target: <= 50 ms), beside the exact set of the same six points as the in-run baseline.
#include <benchmark/benchmark.h>

#include <vector>

#include "vsing/singular/near_singular.h"
#include "vsing/singular/singular_set.h"

using namespace vsing;
using namespace vsing::singular;

namespace {

/// The exact singular set of one four-point object (singular/singular_set), over 64 random uniform objects
/// in turn: the target is <= 10 ms per object.
void BM_SingularSetFourPoints(benchmark::State& st) {
  std::vector<Points3> objs;
  for (int i = 0; i < 64; ++i) objs.push_back(study_object(1, i, "uniform"));
  std::size_t k = 0, centres = 0, runs = 0;
  for (auto _ : st) {
    const SingularSet s = singular_set(objs[k++ % objs.size()]);
    centres += s.centres.size();
    ++runs;
    benchmark::DoNotOptimize(s.centres.data());
  }
  st.counters["centres_per_object"] = static_cast<double>(centres) / static_cast<double>(runs);
}
BENCHMARK(BM_SingularSetFourPoints)->Unit(benchmark::kMillisecond)->UseRealTime();

// Six points: IJCV 2021 scene 1 plus two points of the horopter through its mirror centre, to 6 decimals
// (tests/singular/test_near_singular.cpp: one near-singular centre), or scene 1 plus two generic points.
const Points3 kHoropter6 = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.6, 0.4, 0), Vec3(0.3, 0.9, 0.3),
                            Vec3(1.005084, -0.006314, -0.001671), Vec3(0.585464, 0.556386, 0.260497)};
const Points3 kGeneric6 = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.6, 0.4, 0), Vec3(0.3, 0.9, 0.3),
                           Vec3(0.2, 0.7, 0.8), Vec3(-0.4, 0.3, 0.5)};

void BM_NearSingularSixPoints(benchmark::State& st) {
  const Points3& p = st.range(0) ? kGeneric6 : kHoropter6;
  std::size_t found = 0;
  for (auto _ : st) {
    const NearSingularSet s = near_singular_set(p);
    found = s.centres.size();
    benchmark::DoNotOptimize(s.centres.data());
  }
  st.counters["near_centres"] = static_cast<double>(found);
  st.SetLabel(st.range(0) ? "generic" : "near a horopter");
}
BENCHMARK(BM_NearSingularSixPoints)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Baseline: the exact set of the same six points (the search validates with it, then solves up to 8 subsets).
void BM_ExactSingularSetSixPoints_Baseline(benchmark::State& st) {
  for (auto _ : st) {
    const SingularSet s = singular_set(kHoropter6);
    benchmark::DoNotOptimize(s.centres.data());
  }
}
BENCHMARK(BM_ExactSingularSetSixPoints_Baseline)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
