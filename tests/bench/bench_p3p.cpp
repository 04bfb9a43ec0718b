// Cost per call of the P3P solvers (core/p3p): the fast floating path and the certified exact path on the
// same images (a 64×64 grid of look-at cameras over three points, heights 0.3–0.8), and the certified path
// on cameras exactly on the danger cylinder (double roots: the exact square-free split).
#include <benchmark/benchmark.h>

#include <vector>

#include "vsing/core/p3p.h"
#include "vsing/core/projection.h"

using namespace vsing;

namespace {
struct Images {
  Points3 points = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  std::vector<VecX> xy;
  Images() {
    for (int i = 0; i < 64; ++i)
      for (int j = 0; j < 64; ++j) {
        const Pose p = look_at(Vec3(-0.3 + 0.6 * i / 63.0, -0.3 + 0.6 * j / 63.0, 0.3 + 0.5 * ((i + j) % 7) / 6.0),
                               Vec3::Zero());
        xy.push_back(observe(p, points).xy);
      }
  }
};
const Images& images() {
  static Images g;
  return g;
}

void BM_P3PFast(benchmark::State& st) {
  const Images& g = images();
  std::size_t k = 0;
  for (auto _ : st) {
    P3PResult r = p3p_fast(g.points, g.xy[k++ % g.xy.size()]);
    benchmark::DoNotOptimize(r.solutions.data());
  }
  st.counters["calls/s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_P3PFast);

void BM_P3PCertified(benchmark::State& st) {
  const Images& g = images();
  std::size_t k = 0;
  for (auto _ : st) {
    P3PResult r = p3p_certified(g.points, g.xy[k++ % g.xy.size()]);
    benchmark::DoNotOptimize(r.solutions.data());
  }
  st.counters["calls/s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_P3PCertified);

void BM_P3PCertifiedOnTheCylinder(benchmark::State& st) {
  // Camera at the origin on the circumcylinder of points on the circle (x − 5)² + y² = 25 at Z = 4 (exact).
  const Points3 pts = {Vec3(8, 4, 4), Vec3(2, 4, 4), Vec3(9, -3, 4)};
  VecX xy(6);
  xy << 2, 1, 0.5, 1, 2.25, -0.75;
  for (auto _ : st) {
    P3PResult r = p3p_certified(pts, xy);
    benchmark::DoNotOptimize(r.solutions.data());
  }
}
BENCHMARK(BM_P3PCertifiedOnTheCylinder);
}  // namespace
