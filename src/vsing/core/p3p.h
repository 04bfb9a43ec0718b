// The camera poses that see three world points at the same image (P3P): every real solution of the
// distance equations, with its multiplicity and whether all depths are positive, by a fast floating path
// and a certified exact one (docs/design.md, "P3P").
#pragma once

#include <string>
#include <vector>

#include "vsing/core/pose.h"

namespace vsing {

/// One real solution of the distance equations |λ_i m_i − λ_j m_j| = |P_i − P_j|, m_i = (x_i, y_i, 1) (so λ_i
/// is the camera-frame depth Z of point i), taken with λ_1 > 0 (−λ is the same solution seen through the
/// centre). v = λ_3 / λ_1 is the root of the eliminant quartic R(v) it comes from.
struct P3PSolution {
  Pose w_T_c;              ///< cP = w_R_cᵀ (wP − w_c) reproduces λ_i m_i
  Vec3 depths = Vec3::Zero();  ///< λ_1, λ_2, λ_3 (camera-frame Z of the points)
  double ratio = 0;        ///< v = λ_3 / λ_1
  bool positive = false;   ///< all three depths > 0 (certified on the exact path)
  int multiplicity = 1;    ///< multiplicity of v as a root of R (2 on the danger cylinder)
  /// Two solutions share this v (λ_2 then from a quadratic, measure zero); multiplicity is v's, shared.
  bool shared_ratio = false;
  double v_lo = 0, v_hi = 0;  ///< certified path: the exact box lo < v < hi (lo == hi: v is that double)
  double residual = 0;     ///< max_ij | |cP_i − cP_j| − |P_i − P_j| | / max_ij |P_i − P_j|
};

/// All real solutions, ascending in v.
struct P3PResult {
  std::vector<P3PSolution> solutions;
  bool certified = false;   ///< counts, multiplicities and signs decided in exact arithmetic on the inputs
  bool degenerate = false;  ///< R ≡ 0: infinitely many solutions (e.g. camera on the points' circumcircle)
  double quartic[5] = {0, 0, 0, 0, 0};  ///< R's coefficients, ascending (rounded on the exact path)
  int positive_count() const;  ///< solutions with all depths positive (each counted once)
  int real_count() const { return static_cast<int>(solutions.size()); }
};

/// Fast floating path: R in double, its real roots by derivative brackets with safeguarded Newton, the
/// depths polished by Newton on the distance equations. A critical point where |R| is at rounding level
/// (two roots merging: a camera near the danger cylinder) is retried with R in long double, and if still
/// undecided answered by p3p_certified (then `certified` is true): a filter, exact only where floats cannot
/// tell. Throws vsing::GeometryError on bad input (see p3p_certified).
P3PResult p3p_fast(const Points3& w_points, const VecX& xy);

/// Certified path: R with exact rational coefficients computed from the (double) inputs, its square-free
/// decomposition (multiplicities), Sturm isolation of each distinct real root, exact signs of the depths;
/// the values refined to neighbouring doubles, the depths then polished as on the fast path.
/// Throws vsing::GeometryError for non-finite inputs (an image point at infinity), coincident or collinear
/// points, coincident image points; reports `degenerate` where the solutions are infinitely many.
P3PResult p3p_certified(const Points3& w_points, const VecX& xy);

/// The poses with all depths positive (certified; a double root once), sorted by distance of the centre to
/// w_points' centroid: which solution a servo run converged to. Empty when degenerate.
std::vector<Pose> p3p_solutions(const Points3& w_points, const VecX& xy);

/// Rigid transform mapping camera-frame points onto world points (Kabsch/Horn): w_p = w_R_c c_p + w_c.
Pose absolute_orientation(const Points3& c_points, const Points3& w_points);

}  // namespace vsing
