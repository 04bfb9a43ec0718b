// The pinhole camera model: intrinsics in pixels, the image size, and the image's bounds in normalized
// coordinates (what the field-of-view events and constraint need).
#pragma once

namespace vsing {

/// The image rectangle in normalized coordinates x = X/Z, y = Y/Z, shrunk by a margin in pixels.
struct NormalizedBounds {
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
};

/// Pinhole intrinsics in pixels and the image size: u = u0 + fx x, v = v0 + fy y.
struct Intrinsics {
  double fx = 800, fy = 800, u0 = 320, v0 = 240;
  int width = 640, height = 480;
  /// True when the normalized point (x, y) falls inside the image (borders included).
  bool contains(double x, double y) const {
    const double u = u0 + fx * x, v = v0 + fy * y;
    return u >= 0 && u <= width && v >= 0 && v <= height;
  }
  /// The pixels [margin, width − margin] × [margin, height − margin] in normalized coordinates.
  NormalizedBounds normalized_bounds(double margin_px) const;
};

}  // namespace vsing
