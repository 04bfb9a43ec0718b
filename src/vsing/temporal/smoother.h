// A batch Gauss–Newton smoother over a trajectory's poses (image points + motion prior, normal equations
// through CHOLMOD) and its Monte Carlo check against the marginal blocks of J⁻¹.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "vsing/temporal/batch_information.h"

namespace vsing::temporal {

/// Noisy data along a true trajectory: image points with noise N(0, S⁻¹) at every observed step, and the
/// motion-prior "measurements" z_f = r_f(truth) + N(0, Q_f) (the known motion the prior is centred on).
struct Observations {
  std::vector<VecX> xy;    ///< per step; empty when a point is behind the camera
  std::vector<Vec6> prior;  ///< per prior factor
};
Observations simulate_observations(const std::vector<Pose>& truth, const std::vector<double>& t,
                                   const Points3& w_points, const VecX& s, const PriorOptions& opt,
                                   std::mt19937_64& rng, double z_min = 1e-9);

struct SmootherResult {
  std::vector<Pose> estimate;
  int iterations = 0;
  bool converged = false;
  double cost = 0;  ///< ½ Σ whitened squared residuals at the estimate
};

/// Minimizes ½ Σ_k ‖xy_k − h(T_k)‖²_S + ½ Σ_f ‖r_f(T) − z_f‖²_{Q_f⁻¹} by Gauss–Newton from `init`, with the
/// update T_k ← T_k·exp(δ_k); the normal matrix is the batch information at the current estimate,
/// factorized by CHOLMOD. Converged when max |δ| < tol or a step lowers the cost by less than 1e-12 relative. A step whose pose puts a point behind the camera
/// is halved (at most 10 times).
SmootherResult gauss_newton_smoother(const std::vector<Pose>& init, const std::vector<double>& t,
                                     const Points3& w_points, const VecX& s, const PriorOptions& opt,
                                     const Observations& obs, int max_iterations = 20, double tol = 1e-10,
                                     double z_min = 1e-9);

/// Image residuals xy − h(T) and motion residuals r(T) − z of a trajectory (for the cost and tests).
VecX smoother_residuals(const std::vector<Pose>& T, const std::vector<double>& t, const Points3& w_points,
                        const PriorOptions& opt, const Observations& obs, double z_min = 1e-9);

struct MonteCarloResult {
  int runs = 0;
  int failed = 0;                  ///< runs whose smoother did not converge (excluded)
  std::vector<Mat6> error_moment;  ///< per step E[e eᵀ], e = log(T̄_k⁻¹ T̂_k) (camera frame)
};

/// `runs` seeded simulations (run i uses mt19937_64(seed + i)), each smoothed from the truth (at most 50 GN
/// iterations); the result is
/// independent of the thread count.
MonteCarloResult monte_carlo_smoother(const std::vector<Pose>& truth, const std::vector<double>& t,
                                      const Points3& w_points, const VecX& s, const PriorOptions& opt, int runs,
                                      std::uint64_t seed, double z_min = 1e-9);

/// The memory monte_carlo_smoother keeps: every run's error along the trajectory (a Vec6 per step), in bytes.
double monte_carlo_bytes(int runs, std::size_t steps);
/// Refuses, before any run, `runs` whose monte_carlo_bytes() exceed memory_limit(): an InputError at
/// (where, field) with the estimate and the largest count that fits (`field <= K`).
void check_monte_carlo_memory(int runs, std::size_t steps, const std::string& where, const std::string& field);

}  // namespace vsing::temporal
