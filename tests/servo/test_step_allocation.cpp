// A control step allocates nothing once the controller has sized its stack: a counting global operator new
// (this test binary only) around steps of eq. (19) with the λ_min task (full derivative, log rate) and the
// position task, along the poses of a real run.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "vsing/servo/simulate.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  ++g_allocations;
  const std::size_t al = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace vsing;
using namespace vsing::servo;

namespace {
SimConfig paper_eq19() {
  SimConfig sim;
  sim.points = {Vec3(0.10, 0.00, 0.0), Vec3(-0.05, 0.08, 0.0), Vec3(-0.07, -0.06, 0.0)};
  sim.s = VecX::Ones(6);
  sim.w_T_desired = look_at(Vec3(-0.28, -0.04, 0.5), Vec3(-0.0067, 0.0067, 0));
  ControllerConfig& c = sim.controller;
  c.active_vision.enabled = true;
  c.active_vision.weight = 0.01;
  c.active_vision.gain = 0.1;
  c.active_vision.spec.metric.kind = MetricKind::LambdaMin;
  c.active_vision.spec.derivative = MetricDerivative::Full;
  c.active_vision.spec.normalization = MetricNormalization::LogRate;
  c.position.enabled = true;
  c.position.goal = Vec3(-0.28, -0.04, 0.5);
  c.regularization = 1e-4;
  sim.duration = 3;
  return sim;
}

// Allocations during steps 10..K of a run's poses (the first steps size the stack and L).
long allocations_per_run(const SimConfig& sim) {
  const Pose start = look_at(Vec3(0.30, 0.04, 0.5), Vec3(-0.0067, 0.0067, 0));
  const SimResult r = simulate(sim, start);
  std::vector<Features> f;
  for (const auto& s : r.trajectory.steps) f.push_back(observe(s.w_T_c, sim.points));
  const ServoScene scene = make_scene(sim);
  Controller ctl(sim.controller, sim.camera);
  MatX6 L;
  Vec6 sum = Vec6::Zero();
  for (std::size_t k = 0; k < 10; ++k) sum += ctl.step(scene, r.trajectory.steps[k].w_T_c, f[k], L).v;
  const long before = g_allocations.load();
  for (std::size_t k = 10; k < f.size(); ++k) sum += ctl.step(scene, r.trajectory.steps[k].w_T_c, f[k], L).v;
  const long after = g_allocations.load();
  EXPECT_TRUE(sum.allFinite());
  EXPECT_GT(f.size(), 100u);
  return after - before;
}
}  // namespace

TEST(ServoStep, Eq19LambdaMinStepDoesNotAllocate) { EXPECT_EQ(allocations_per_run(paper_eq19()), 0); }

TEST(ServoStep, CountingOperatorNewSeesAllocations) {
  // The counter itself works (a test of the test): one vector allocates at least once.
  const long before = g_allocations.load();
  std::vector<double> v(100);
  v[3] = 1;
  EXPECT_GE(g_allocations.load() - before, 1);
  EXPECT_EQ(v[3], 1);
}
