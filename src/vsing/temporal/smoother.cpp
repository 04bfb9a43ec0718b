// Gauss–Newton smoothing of a trajectory and its Monte Carlo covariance.
#include "vsing/temporal/smoother.h"

#include <tbb/parallel_for.h>

#include <cmath>

#include "vsing/core/cancel.h"
#include "vsing/core/interaction.h"
#include "vsing/io/memory_budget.h"
#include "vsing/temporal/se3_jacobians.h"
#include "vsing/temporal/selected_inverse.h"

namespace vsing::temporal {

Observations simulate_observations(const std::vector<Pose>& truth, const std::vector<double>& t,
                                   const Points3& pts, const VecX& s, const PriorOptions& opt, std::mt19937_64& rng,
                                   double z_min) {
  std::normal_distribution<double> g;
  Observations o;
  const int N = static_cast<int>(truth.size());
  o.xy.resize(N);
  Features f;
  for (int k = 0; k < N; ++k) {
    if (!try_observe(truth[k], pts, f, z_min)) continue;
    o.xy[k] = f.xy;
    for (int r = 0; r < f.xy.size(); ++r) o.xy[k][r] += g(rng) / std::sqrt(s[r]);
  }
  const int nf = N - opt.factor_size() + 1;
  for (int i = 0; i < nf; ++i) {
    const PriorFactor pf = motion_factor(truth, t, i, opt, false);
    Vec6 z = pf.r;
    for (int r = 0; r < 6; ++r) z[r] += g(rng) / std::sqrt(pf.info[r]);
    o.prior.push_back(z);
  }
  return o;
}

VecX smoother_residuals(const std::vector<Pose>& T, const std::vector<double>& t, const Points3& pts,
                        const PriorOptions& opt, const Observations& obs, double z_min) {
  std::vector<double> r;
  Features f;
  for (std::size_t k = 0; k < T.size(); ++k) {
    if (obs.xy[k].size() == 0) continue;
    if (!try_observe(T[k], pts, f, z_min)) throw BehindCameraError(0, 0.0);
    for (int i = 0; i < f.xy.size(); ++i) r.push_back(obs.xy[k][i] - f.xy[i]);
  }
  for (std::size_t i = 0; i < obs.prior.size(); ++i) {
    const Vec6 ri = motion_factor(T, t, static_cast<int>(i), opt, false).r - obs.prior[i];
    for (int c = 0; c < 6; ++c) r.push_back(ri[c]);
  }
  return Eigen::Map<VecX>(r.data(), static_cast<Eigen::Index>(r.size()));
}

namespace {
double cost_of(const std::vector<Pose>& T, const std::vector<double>& t, const Points3& pts, const VecX& s,
               const PriorOptions& opt, const Observations& obs, double z_min) {
  double c = 0;
  Features f;
  for (std::size_t k = 0; k < T.size(); ++k) {
    if (obs.xy[k].size() == 0) continue;
    if (!try_observe(T[k], pts, f, z_min)) return std::numeric_limits<double>::infinity();
    c += (obs.xy[k] - f.xy).cwiseAbs2().dot(s);
  }
  for (std::size_t i = 0; i < obs.prior.size(); ++i) {
    const PriorFactor pf = motion_factor(T, t, static_cast<int>(i), opt, false);
    c += (pf.r - obs.prior[i]).cwiseAbs2().dot(pf.info);
  }
  return 0.5 * c;
}
}  // namespace

SmootherResult gauss_newton_smoother(const std::vector<Pose>& init, const std::vector<double>& t, const Points3& pts,
                                     const VecX& s, const PriorOptions& opt, const Observations& obs,
                                     int max_iterations, double tol, double z_min) {
  SmootherResult res;
  res.estimate = init;
  const int N = static_cast<int>(init.size());
  std::vector<Pose>& T = res.estimate;
  double cost = cost_of(T, t, pts, s, opt, obs, z_min);
  const CancelToken* cancel = current_cancel_token();
  for (int it = 0; it < max_iterations; ++it) {
    throw_if_cancelled(cancel);
    BatchInformation bi = build_batch_information(T, t, pts, s, opt, z_min);
    // The image term uses only the steps with data (the information of a step without data is zero).
    VecX g = VecX::Zero(6 * N);  // gradient of the cost: −Σ Jᵀ W (residual)
    Features f;
    for (int k = 0; k < N; ++k) {
      if (obs.xy[k].size() == 0) {
        bi.F[k].setZero();
        continue;
      }
      if (!try_observe(T[k], pts, f, z_min)) throw BehindCameraError(0, 0.0);
      const MatX6 L = interaction_matrix(f);
      g.segment<6>(6 * k) -= L.transpose() * (s.asDiagonal() * (obs.xy[k] - f.xy));
    }
    for (std::size_t i = 0; i < bi.priors.size(); ++i) {
      const PriorFactor& pf = bi.priors[i];
      const Vec6 wr = pf.info.cwiseProduct(pf.r - obs.prior[i]);
      for (int a = 0; a < pf.count; ++a) g.segment<6>(6 * (pf.first + a)) += pf.J[a].transpose() * wr;
    }
    const InformationFactor H(assemble_lower(bi));
    const VecX delta = -H.solve(g);
    // Backtracking: halve the step until the cost does not increase (and no point falls behind a camera).
    double step = 1.0;
    std::vector<Pose> trial(N);
    double trial_cost = std::numeric_limits<double>::infinity();
    bool accepted = false;
    for (int h = 0; h < 12; ++h, step *= 0.5) {
      for (int k = 0; k < N; ++k) trial[k] = T[k] * se3_exp(step * delta.segment<6>(6 * k));
      trial_cost = cost_of(trial, t, pts, s, opt, obs, z_min);
      if (trial_cost <= cost) {
        accepted = true;
        break;
      }
    }
    res.iterations = it + 1;
    if (!accepted) {
      // No step along the GN direction lowers the cost: stationary to working precision when the full
      // step is already tiny relative to the pose scale, otherwise a failure.
      res.converged = delta.cwiseAbs().maxCoeff() < 1e-6;
      break;
    }
    T.swap(trial);
    const double decrease = cost - trial_cost;
    cost = trial_cost;
    // Near the cylinder GN converges only linearly (the residual curvature is comparable to the weak
    // direction of the information): a step that no longer lowers the cost (relative 1e-12) also ends it.
    if (step * delta.cwiseAbs().maxCoeff() < tol || decrease <= 1e-12 * cost) {
      res.converged = true;
      break;
    }
  }
  res.cost = cost;
  return res;
}

MonteCarloResult monte_carlo_smoother(const std::vector<Pose>& truth, const std::vector<double>& t, const Points3& pts,
                                      const VecX& s, const PriorOptions& opt, int runs, std::uint64_t seed,
                                      double z_min) {
  const int N = static_cast<int>(truth.size());
  std::vector<std::vector<Vec6>> err(runs);
  std::vector<unsigned char> ok(runs, 0);
  const CancelToken* cancel = current_cancel_token();  // the caller's, installed in every run
  tbb::parallel_for(0, runs, [&](int i) {
    const CancelScope scope(cancel);
    throw_if_cancelled(cancel);
    std::mt19937_64 rng(seed + static_cast<std::uint64_t>(i));
    const Observations obs = simulate_observations(truth, t, pts, s, opt, rng, z_min);
    SmootherResult r;
    try {
      r = gauss_newton_smoother(truth, t, pts, s, opt, obs, 50, 1e-10, z_min);
    } catch (const GeometryError&) {
      return;
    }
    if (!r.converged) return;
    ok[i] = 1;
    err[i].resize(N);
    for (int k = 0; k < N; ++k) err[i][k] = se3_log(truth[k].inverse() * r.estimate[k]);
  });
  MonteCarloResult mc;
  mc.runs = runs;
  mc.error_moment.assign(N, Mat6::Zero());
  int good = 0;
  for (int i = 0; i < runs; ++i) {  // serial, in run order: the same sums for any thread count
    if (!ok[i]) {
      ++mc.failed;
      continue;
    }
    ++good;
    for (int k = 0; k < N; ++k) mc.error_moment[k] += err[i][k] * err[i][k].transpose();
  }
  for (auto& M : mc.error_moment) M /= std::max(good, 1);
  return mc;
}

double monte_carlo_bytes(int runs, std::size_t steps) {
  return static_cast<double>(runs) * (48.0 * static_cast<double>(steps) + 64.0);  // + a vector header and flag per run
}

void check_monte_carlo_memory(int runs, std::size_t steps, const std::string& where, const std::string& field) {
  const double fit = std::floor(memory_limit() / monte_carlo_bytes(1, steps));
  check_memory(where, field, monte_carlo_bytes(runs, steps), std::to_string(runs) + " runs x " + std::to_string(steps) + " steps",
               field + " <= " + std::to_string(static_cast<long long>(fit)));
}

}  // namespace vsing::temporal
