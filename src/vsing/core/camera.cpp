// The pinhole camera's image bounds in normalized coordinates.
#include "vsing/core/camera.h"

namespace vsing {

NormalizedBounds Intrinsics::normalized_bounds(double m) const {
  NormalizedBounds b;
  b.x_lo = (m - u0) / fx;
  b.x_hi = (width - m - u0) / fx;
  b.y_lo = (m - v0) / fy;
  b.y_hi = (height - m - v0) / fy;
  return b;
}

}  // namespace vsing
