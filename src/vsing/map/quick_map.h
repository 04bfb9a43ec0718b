// The quick map: the one map of `vsing sweep --slice | --vertical | --box | --cylindrical | --poses ...` and
// of vsing.sweep(points, slice=..., ...), from a typed request. It is made into a one-map `sweep:` section and
// read by parse_sweep_section, so a quick map is checked as a scenario's map is; every error names the
// request's own member (`extent`, `cone`, `look_at`, ...), which the command line turns into its flag and
// Python keeps (vsing.sweep's keywords are these names).
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "vsing/map/map_spec.h"

namespace vsing::map {

struct QuickMapRequest {
  /// The map's name; none: the section's default ("map1").
  std::optional<std::string> name = std::string("slice");
  /// The grid: "x=C", "y=C" (vertical planes), "z=H" (the horizontal plane at height H), "vertical" (the
  /// plane through the cylinder's axis at azimuth_deg), "box" or "cylindrical"; empty for a pose list.
  std::string slice;
  std::string poses;        ///< a pose file (a list map), instead of a slice
  std::string pose_format;  ///< the format of `poses`: empty or "auto" (by extension), else a pose format's name
  /// lo, hi per axis: 4 numbers for a plane or "vertical" (u, v | radial, height), 6 for "box" (x, y, z).
  std::vector<double> extent;
  /// Samples per axis (whole numbers): one for every axis or one per axis; empty: the section's default.
  std::vector<double> resolution;
  double azimuth_deg = 0;               ///< "vertical": from the first point, about the cylinder's axis
  std::vector<double> r, theta_deg, z;  ///< "cylindrical": lo, hi each (theta_deg may be empty: 0, 360)
  /// Where the optical axis points: "centroid", "circumcentre" ("circumcenter"), a point written "x,y,z", or
  /// a point. None: the centroid (for a pose list: the file's own orientations).
  std::optional<std::variant<std::string, std::vector<double>>> look_at;
  double roll_deg = 0;         ///< about the optical axis
  std::vector<double> fixed;   ///< qw, qx, qy, qz: one w_R_c everywhere, instead of look_at
  std::vector<double> cone;    ///< K, half angle (degrees): K seeded orientations around the look-at direction
  double seed = 1;             ///< of the cone's orientations (a whole number >= 0)
  std::vector<std::string> fields;          ///< empty: every field of the map
  std::optional<double> singular_threshold;  ///< none: MapSpec's default
  bool fov = false;            ///< `valid` also requires the points inside the scenario camera's image
};

/// The quick map's spec for scenario `sc` (its points, cylinder and camera). Throws InputError("", 0, FIELD,
/// message), FIELD a member of QuickMapRequest ("extent", "cone", ...; the parser's key of the section is
/// never shown); an error inside the pose file keeps that file and its line.
MapSpec quick_map(const QuickMapRequest& request, const Scenario& sc);

}  // namespace vsing::map
