// SE(3) Jacobians for right-multiplied perturbations w_T_c ← w_T_c·exp([ξ]), ξ = (ν, ω) in the camera frame:
// the adjoint, the small adjoint ad, the inverse right Jacobian and the relative-pose residual.
#pragma once

#include "vsing/core/pose.h"

namespace vsing::temporal {

/// Ad_T = [R  [t]×R; 0  R], so that T·exp(ξ)·T⁻¹ = exp(Ad_T ξ) (twist order ν, ω).
Mat6 adjoint(const Pose& T);

/// ad_ξ = [[ω]×  [ν]×; 0  [ω]×] (the Lie bracket of se(3) as a matrix).
Mat6 small_adjoint(const Vec6& xi);

/// Inverse right Jacobian of SE(3): log(exp(ξ)·exp(δ)) = ξ + Jr⁻¹(ξ) δ + O(δ²), from the Bernoulli series
/// Jr⁻¹ = Σ Bₙ⁺/n! adₙ = I + ½ ad + ad²/12 − ad⁴/720 + …, summed to n = 20 (error < 1e-15 relative for
/// rotation angles θ ≤ 1 rad). Throws GeometryError when θ > 1 rad (a step too large for a motion prior).
Mat6 right_jacobian_inverse(const Vec6& xi);

/// r = log(T_a⁻¹ T_b), the twist from a to b in a's frame, and its Jacobians with respect to right
/// perturbations of T_a and T_b: J_r_a = −Jr⁻¹(r)·Ad(exp(−r)), J_r_b = Jr⁻¹(r).
Vec6 relative_twist(const Pose& T_a, const Pose& T_b, Mat6* J_r_a = nullptr, Mat6* J_r_b = nullptr);

}  // namespace vsing::temporal
