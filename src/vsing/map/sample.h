// The numbers a map records at one sample: everything `vsing eval` gives (features, σ's, rank, cond, det L,
// trace/det/logdet/λ of F, distance to the cylinder) plus sign(det L), the orientation-free field
// det(L)·(Z1 Z2 Z3)³, `singular` and `valid`; min/max/mean over the orientations of a cone policy.
#pragma once

#include <vector>

#include "vsing/core/evaluate.h"
#include "vsing/io/scenario.h"
#include "vsing/map/map_spec.h"

namespace vsing::map {

/// Evaluates the samples of one map into rows of the selected fields (no allocation per sample).
class SampleEvaluator {
 public:
  /// `camera` is needed when spec.fov (InputError otherwise, raised by the caller's validation).
  SampleEvaluator(const MapSpec& spec, const EvalContext& ctx, const std::optional<Intrinsics>& camera);

  std::size_t field_count() const { return selected_.size(); }
  /// Fills `out` (field_count() doubles) for sample `index`, and returns its camera centre. `key`, when
  /// given, receives (valid, singular, σ_min) whatever the selected fields (σ_min: the cone's minimum).
  /// Throws GeometryError when a look-at target coincides with the centre.
  Vec3 evaluate(std::uint64_t index, double* out, double* key = nullptr) const;

 private:
  /// One orientation's numbers in the internal layout; false when the sample is not valid.
  bool eval_one(const Pose& w_T_c, double* all) const;
  Pose orientation_at(std::uint64_t index, int k, const Vec3& w_c) const;

  const MapSpec& spec_;
  const EvalContext& ctx_;
  std::optional<Intrinsics> camera_;
  std::vector<std::string> all_;  ///< available_fields() of the spec
  std::vector<int> selected_;     ///< indices into all_
  int n_points_;
};

}  // namespace vsing::map
