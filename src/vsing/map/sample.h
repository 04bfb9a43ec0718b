// The numbers a map records at one sample: everything `vsing eval` gives (features, σ's, rank, cond, det L,
// trace/det/logdet/λ of F, distance to the cylinder) plus sign(det L), the orientation-free field
// det(L)·(Z1 Z2 Z3)³, `singular` and `valid`; min/max/mean over the orientations of a cone policy.
#pragma once

#include <optional>
#include <vector>

#include "vsing/core/camera.h"
#include "vsing/core/evaluate.h"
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
  /// The same for samples [first, first + count): rows of field_count() doubles in `out`, centres in
  /// `centres`, 3 keys per sample in `keys`. Three-point metrics go through the batched kernels, so a block
  /// is several times faster per sample than one sample at a time, with the same bytes.
  void evaluate(std::uint64_t first, std::size_t count, double* out, Vec3* centres, double* keys = nullptr) const;

 private:
  /// Three points: one orientation's pose-only numbers in the internal layout (quaternion, image points,
  /// depths, distance to the cylinder, in_fov; the metric slots NaN) and its L; false when a point is not
  /// in front of the camera.
  bool geometry(const Pose& w_T_c, double* v, Mat6& Lm) const;
  /// The pose's own slots of a record (quaternion and distance to the cylinder when selected, NaN
  /// elsewhere), and the flags reset.
  void pose_fields(const Pose& w_T_c, double* v) const;
  /// Writes the metric slots (and singular, valid) of one orientation's record.
  void store_metrics(const Metrics& m, double* v) const;
  /// Records of `count` orientations (internal layout, consecutive).
  void eval_orientations(const Pose* poses, std::size_t count, double* records) const;
  Pose orientation_at(std::uint64_t index, int k, const Vec3& w_c) const;

  const MapSpec& spec_;
  const EvalContext& ctx_;
  std::optional<Intrinsics> camera_;
  std::vector<std::string> all_;  ///< available_fields() of the spec
  std::vector<int> selected_;     ///< indices into all_
  int n_points_;
  bool need_quaternion_ = false, need_cylinder_ = false, need_uv_ = false;
  std::vector<int> direct_;  ///< without a cone: the record slot of each selected field (negative: u, v)
};

}  // namespace vsing::map
