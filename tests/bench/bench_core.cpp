// Cost per pose of the core: build L for three points and compute every metric; plus the references the
// issue quotes (Eigen's JacobiSVD and SelfAdjointEigenSolver on 6×6), the 6×6 eigenvalue kernel one matrix
// at a time and batched, and the metric gradient.
#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "vsing/core/eigen6.h"
#include "vsing/core/evaluate.h"
#include "vsing/core/interaction.h"
#include "vsing/core/metric_gradient.h"
#include "vsing/core/singular_locus.h"

using namespace vsing;

namespace {
struct Grid {
  std::vector<Pose> poses;
  EvalContext ctx;
  Grid() {
    ctx.points = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
    ctx.s = VecX::Ones(6);
    ctx.singular = SingularLocus::of_cylinder(singularity_cylinder(ctx.points));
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

// The C++ side of tests/bench/bench_python.py: 10⁶ look-at poses given as [cx, cy, cz, qw, qx, qy, qz] rows
// (what vsing.evaluate receives), converted and evaluated in blocks through evaluate_poses on one thread.
// BM_EvaluatePosesBatched writes into the same output arrays every iteration (vsing.evaluate(..., out=ev));
// BM_EvaluatePosesBatchedFresh allocates them per iteration as numpy does for a new result (malloc, not
// zero-filled, huge pages requested above 4 MB), so the kernel's first touch of fresh pages is in both.
namespace {
struct FreshBuffer {
  double* p = nullptr;
  explicit FreshBuffer(std::size_t n) {
    const std::size_t bytes = n * sizeof(double);
    p = static_cast<double*>(std::malloc(bytes));
#ifdef MADV_HUGEPAGE
    if (bytes >= (4u << 20)) {  // numpy's rule: madvise(MADV_HUGEPAGE) on the pages of allocations >= 4 MB
      const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
      const auto lo = (reinterpret_cast<std::uintptr_t>(p) + page - 1) / page * page;
      const auto hi = (reinterpret_cast<std::uintptr_t>(p) + bytes) / page * page;
      if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
    }
#endif
  }
  ~FreshBuffer() { std::free(p); }
  FreshBuffer(const FreshBuffer&) = delete;
  FreshBuffer& operator=(const FreshBuffer&) = delete;
};

template <bool kFresh>
void evaluate_poses_batched(benchmark::State& st) {
  const std::size_t N = static_cast<std::size_t>(st.range(0));
  EvalContext ctx = grid().ctx;
  std::vector<double> rows(7 * N);
  for (std::size_t k = 0; k < N; ++k) {
    const double u = static_cast<double>(k % 1000) / 999.0, v = static_cast<double>(k / 1000 % 1000) / 999.0;
    const Pose p = look_at(Vec3(-0.3 + 0.6 * u, -0.3 + 0.6 * v, 0.5), Vec3(-0.0067, 0.0067, 0));
    const Eigen::Quaterniond q = p.quaternion();
    const double r[7] = {p.w_c.x(), p.w_c.y(), p.w_c.z(), q.w(), q.x(), q.y(), q.z()};
    std::copy(r, r + 7, &rows[7 * k]);
  }
  std::vector<double> xy(6 * N), Z(3 * N), sigma(6 * N), c(N), dl(N), tf(N), df(N), ld(N), lmin(N), lmax(N), cyl(N);
  std::vector<int> rank(N);
  std::unique_ptr<bool[]> valid(new bool[N]);
  constexpr std::size_t kBlock = 2048;
  std::vector<Pose> local;
  local.reserve(kBlock);
  for (auto _ : st) {
    // Fresh: 14 arrays of numpy's sizes (rank and valid as int / bool, the rest double), written once.
    std::optional<FreshBuffer> f[11];
    std::unique_ptr<int[]> frank;
    std::unique_ptr<bool[]> fvalid;
    double* d[11] = {xy.data(), Z.data(), sigma.data(), c.data(), dl.data(), tf.data(), df.data(), ld.data(),
                     lmin.data(), lmax.data(), cyl.data()};
    int* rk = rank.data();
    bool* vd = valid.get();
    if constexpr (kFresh) {
      const std::size_t widths[11] = {6, 3, 6, 1, 1, 1, 1, 1, 1, 1, 1};
      for (int i = 0; i < 11; ++i) d[i] = f[i].emplace(widths[i] * N).p;
      frank.reset(new int[N]), fvalid.reset(new bool[N]);
      rk = frank.get(), vd = fvalid.get();
    }
    for (std::size_t lo = 0; lo < N; lo += kBlock) {
      const std::size_t hi = std::min(N, lo + kBlock);
      local.clear();
      for (std::size_t k = lo; k < hi; ++k) {
        const double* r = &rows[7 * k];
        local.push_back(Pose::from_quaternion(Vec3(r[0], r[1], r[2]), r[3], r[4], r[5], r[6]));
      }
      EvalColumns o{d[0] + 6 * lo, d[1] + 3 * lo, d[2] + 6 * lo, rk + lo, d[3] + lo, d[4] + lo, d[5] + lo, d[6] + lo,
                    d[7] + lo, d[8] + lo, d[9] + lo, d[10] + lo, vd + lo};
      evaluate_poses(local.data(), local.size(), ctx, o);
    }
    benchmark::DoNotOptimize(d[2]);
    benchmark::ClobberMemory();
  }
  st.counters["poses/s"] = benchmark::Counter(static_cast<double>(st.iterations() * N), benchmark::Counter::kIsRate);
}
}  // namespace

void BM_EvaluatePosesBatched(benchmark::State& st) { evaluate_poses_batched<false>(st); }
void BM_EvaluatePosesBatchedFresh(benchmark::State& st) { evaluate_poses_batched<true>(st); }
BENCHMARK(BM_EvaluatePosesBatched)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EvaluatePosesBatchedFresh)->Arg(1000000)->Unit(benchmark::kMillisecond);

// The singular locus's queries (core/singular_locus.h), per query over 4096 random camera centres: the
// baseline is the cylinder's own signed_distance in the same run; the locus adds its kind's switch.
namespace {
struct LocusQueries {
  std::vector<Vec3> c;
  SingularLocus cyl, pts;
  LocusQueries() {
    std::mt19937 rng(7);
    std::normal_distribution<double> g;
    for (int i = 0; i < 4096; ++i) c.emplace_back(g(rng), g(rng), g(rng));
    Cylinder cy;
    cy.center = Vec3(0.1, 0.2, 0);
    cy.axis = Vec3(0.3, 0.1, 1).normalized();
    cy.radius = 0.4;
    cyl = SingularLocus::of_cylinder(cy);
    pts = SingularLocus::of_points({Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(-1, 0, 0), Vec3(0, -1, 0),
                                    Vec3(0, 0, -1)});
  }
};
const LocusQueries& locus_queries() {
  static const LocusQueries q;
  return q;
}
}  // namespace

static void BM_CylinderSignedDistance_Baseline(benchmark::State& st) {
  const auto& q = locus_queries();
  for (auto _ : st)
    for (const Vec3& c : q.c) benchmark::DoNotOptimize(q.cyl.cylinder.signed_distance(c));
  st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(q.c.size()));
}
BENCHMARK(BM_CylinderSignedDistance_Baseline);

static void BM_LocusDistance(benchmark::State& st) {
  const auto& q = locus_queries();
  const SingularLocus& s = st.range(0) ? q.pts : q.cyl;
  for (auto _ : st)
    for (const Vec3& c : q.c) benchmark::DoNotOptimize(s.distance(c));
  st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(q.c.size()));
  st.SetLabel(st.range(0) ? "6 centres" : "cylinder");
}
BENCHMARK(BM_LocusDistance)->Arg(0)->Arg(1);

static void BM_LocusSegment(benchmark::State& st) {
  const auto& q = locus_queries();
  const SingularLocus& s = st.range(0) ? q.pts : q.cyl;
  for (auto _ : st)
    for (std::size_t i = 1; i < q.c.size(); ++i) benchmark::DoNotOptimize(s.closest_approach(q.c[i - 1], q.c[i]));
  st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(q.c.size() - 1));
  st.SetLabel(st.range(0) ? "6 centres" : "cylinder");
}
BENCHMARK(BM_LocusSegment)->Arg(0)->Arg(1);
