// The batch Fisher information of a trajectory's N poses (6N × 6N): the image information F_k = L_kᵀ S L_k
// of every step on the block diagonal plus the information of a motion prior between consecutive poses,
// linearized on SE(3) with right-multiplied perturbations w_T_c,k ← w_T_c,k·exp([ξ_k]) (ξ_k in camera k's
// frame). Random walk: block-tridiagonal; constant velocity: block-pentadiagonal.
#pragma once

#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "vsing/config/schema.h"
#include "vsing/core/pose.h"

namespace vsing::temporal {

using SparseMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

enum class MotionPrior {
  /// The pose does a random walk around the known motion: log(T_k⁻¹T_{k+1}) = u_k dt_k + w_k,
  /// w_k ~ N(0, dt_k·Q_c), Q_c = diag(q_t I₃, q_r I₃) (q in m²/s and rad²/s).
  RandomWalk,
  /// The twist does a random walk (white-noise acceleration, no velocity state): with
  /// v_k = log(T_k⁻¹T_{k+1}) / dt_k, v_k − v_{k−1} = a_k + w_k, w_k ~ N(0, ½(dt_{k−1} + dt_k)·Q_c)
  /// (q in m²/s³ and rad²/s³). Couples three consecutive poses.
  ConstantVelocity
};
/// "random_walk" or "constant_velocity"; throws vsing::Error naming the valid choices.
MotionPrior parse_motion_prior(const std::string& name);
std::string to_string(MotionPrior p);

struct PriorOptions {
  MotionPrior kind = MotionPrior::RandomWalk;
  double q_trans = 1e-4;  ///< process-noise density of the translation
  double q_rot = 1e-4;    ///< process-noise density of the rotation

  /// The keys of a scenario's `temporal` section that set the prior (flat, as the section writes them).
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.choice("prior", o.kind, config::choices<MotionPrior>({MotionPrior::RandomWalk, MotionPrior::ConstantVelocity}, &to_string, &parse_motion_prior),
             "the motion prior between consecutive poses");
    v.number("process_noise", o.q_trans, config::greater_than(0), "m²/s or m²/s³",
             "process-noise density q of the translation (random walk m²/s, constant velocity m²/s³)");
    v.number("process_noise_rot", o.q_rot, config::greater_than(0), "rad²/s or rad²/s³",
             "q of the rotation (in a scenario: the value of `process_noise` when not given)");
  }
  /// Block bandwidth of J: 1 (random walk) or 2 (constant velocity).
  int bandwidth() const { return kind == MotionPrior::RandomWalk ? 1 : 2; }
  /// Poses one factor couples: 2 or 3.
  int factor_size() const { return bandwidth() + 1; }
};

/// One motion-prior factor on poses first .. first + count − 1: residual r (before subtracting its
/// measurement), Jacobians J[i] = ∂r/∂ξ_{first+i}, and the diagonal of its information Q⁻¹.
struct PriorFactor {
  int first = 0;
  int count = 2;
  Vec6 r = Vec6::Zero();
  Mat6 J[3];
  Vec6 info = Vec6::Zero();
};

/// The motion-prior residual of the factor starting at pose `first` (0 ≤ first ≤ N − count), with its
/// Jacobians when `with_jacobians`. Random walk: r = log(T_f⁻¹T_{f+1}); constant velocity:
/// r = log(T_{f+1}⁻¹T_{f+2})/dt_{f+1} − log(T_f⁻¹T_{f+1})/dt_f.
PriorFactor motion_factor(const std::vector<Pose>& w_T_c, const std::vector<double>& t, int first,
                          const PriorOptions& opt, bool with_jacobians = true);

/// Everything J is made of, per step and per factor.
struct BatchInformation {
  int N = 0;
  int bandwidth = 1;
  std::vector<Mat6> F;                  ///< image information per step (zero when a point is behind)
  std::vector<unsigned char> observed;  ///< 0 when a point is at Z <= z_min (no image at that step)
  std::vector<PriorFactor> priors;      ///< factor f starts at pose f
};

/// Builds the blocks at the given poses. s: diagonal of S (2n). Precondition: t.size() == w_T_c.size() ≥ 2;
/// q_trans, q_rot > 0 (vsing::Error otherwise).
BatchInformation build_batch_information(const std::vector<Pose>& w_T_c, const std::vector<double>& t,
                                         const Points3& w_points, const VecX& s, const PriorOptions& opt,
                                         double z_min = 1e-9);

/// The lower triangle of J (6N × 6N) in compressed column form, every entry of the block band stored
/// (explicit zeros included), assembled directly without triplets: O(N) time and memory.
SparseMat assemble_lower(const BatchInformation& bi);

/// The block (i, j) of J (any i, j), computed from the factors: for tests and the causal recursions.
Mat6 information_block(const BatchInformation& bi, int i, int j);

}  // namespace vsing::temporal
