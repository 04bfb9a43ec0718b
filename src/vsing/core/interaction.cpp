// Interaction matrices of image points.
#include "vsing/core/interaction.h"

#include <cassert>

namespace vsing {

Mat26 interaction_point(double x, double y, double Z) {
  const double iz = 1.0 / Z;
  Mat26 L;
  L << -iz, 0.0, x * iz, x * y, -(1.0 + x * x), y,  //
      0.0, -iz, y * iz, 1.0 + y * y, -x * y, -x;
  return L;
}

MatX6 interaction_matrix(const Features& f) {
  const int n = f.size();
  MatX6 L(2 * n, 6);
  for (int i = 0; i < n; ++i) L.middleRows<2>(2 * i) = interaction_point(f.xy[2 * i], f.xy[2 * i + 1], f.Z[i]);
  return L;
}

Mat6 interaction_matrix3(const Features& f) {
  assert(f.size() == 3);
  Mat6 L;
  for (int i = 0; i < 3; ++i) L.middleRows<2>(2 * i) = interaction_point(f.xy[2 * i], f.xy[2 * i + 1], f.Z[i]);
  return L;
}

Row6 depth_interaction(double x, double y, double Z) {
  Row6 r;
  r << 0.0, 0.0, -1.0, -y * Z, x * Z, 0.0;
  return r;
}

}  // namespace vsing
