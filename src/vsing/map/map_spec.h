// What a singularity map samples: a set of camera centres (planar slices, 3D boxes, cylindrical grids, pose
// lists), an orientation policy at each centre, the fields to record, and their parsing from a scenario's
// `sweep:` section with field-level errors (its JSON: map_spec_json.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vsing/core/pose.h"

namespace vsing {
// vsing/config/yaml_section.h and vsing/config/scenario.h: only the section parser needs them, not this header's users.
class YamlSection;
struct Scenario;
}  // namespace vsing

namespace vsing::map {

/// `n` samples evenly spaced over [lo, hi], end points included; n == 1 gives the midpoint.
struct Range {
  double lo = 0, hi = 0;
  long n = 1;
  double at(long i) const { return n == 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1); }
  double spacing() const { return n > 1 ? (hi - lo) / static_cast<double>(n - 1) : 0.0; }
};

enum class GridKind { Plane, Box, Cylindrical, List };

/// The camera centres of a map, indexed 0..size()-1, first axis fastest.
struct PositionGrid {
  GridKind kind = GridKind::Plane;
  std::string shape;           ///< as the user named it: horizontal, vertical, plane, box, cylindrical, list
  // Plane: w_c = origin + u·e_u + v·e_v.  Box: (x, y, z).  Cylindrical: centre + z·axis + r(cosθ e1 + sinθ e2).
  Vec3 origin = Vec3::Zero(), e_u = Vec3::UnitX(), e_v = Vec3::UnitY();
  Vec3 axis = Vec3::UnitZ(), e1 = Vec3::UnitX(), e2 = Vec3::UnitY();
  Range a, b, c;               ///< (u, v) | (x, y, z) | (r, θ[rad], z)
  std::vector<Pose> list;      ///< List: the poses of the file
  std::string list_file;

  std::uint64_t size() const;
  Vec3 position(std::uint64_t index) const;
  /// Plane coordinates (u, v) of a sample of a planar grid.
  Vec2 plane_uv(std::uint64_t index) const;
  bool planar() const { return kind == GridKind::Plane; }
};

enum class OrientationKind { LookAt, Fixed, Cone, File };

struct OrientationPolicy {
  OrientationKind kind = OrientationKind::LookAt;
  Vec3 target = Vec3::Zero();  ///< LookAt / Cone
  double roll = 0;             ///< radians, about the optical axis
  Mat3 w_R_c = Mat3::Identity();  ///< Fixed
  int count = 1;               ///< Cone: K orientations per centre
  double half_angle = 0;       ///< Cone: radians
  std::uint64_t seed = 1;      ///< Cone
};

/// One named map.
struct MapSpec {
  std::string name = "map";
  PositionGrid grid;
  OrientationPolicy orientation;
  std::vector<std::string> fields;  ///< selected fields (all available ones when the user gave none)
  double singular_threshold = 1e-3; ///< `singular` = σ_min/σ_max below this
  bool fov = false;                 ///< `valid` also requires every point inside the image
  std::uint64_t chunk_size = 16384;

  /// Throws InputError("", 0, field, message) for the first bad member, `field` being its scenario key:
  /// name (letters, digits, '_', '-'), the grid's ranges (u, v | x, y, z | r, theta_deg, z: finite, lo <= hi,
  /// n >= 1; r >= 0; a span of at most 360°), u_axis / v_axis (unit, not parallel), poses_file (a list with
  /// poses), resolution (at most kMaxSamples samples), orientation.count ([1, 100000]),
  /// orientation.half_angle_deg ([0, 90)), orientation.quaternion (a rotation), singular_threshold (> 0),
  /// fields (at least one), chunk_size ([1, 4194304]). parse_sweep_section re-throws it at the map's line;
  /// run_map runs it first.
  void check() const;
  // Its JSON (everything that determines the bytes of the outputs, for resume/merge checks and
  // provenance): map_spec_json.h.
};

/// Every field a map of this policy can record for n points, in output order (see docs/conventions.md).
std::vector<std::string> available_fields(const PositionGrid& grid, const OrientationPolicy& o, bool with_fov, int n,
                                          bool with_cylinder);

/// Resolves the user's field names (aliases sigma_min → sigma_6, sigma_max → sigma_1) into output order.
/// Throws InputError naming the unknown field and listing the available ones.
std::vector<std::string> select_fields(const std::vector<std::string>& requested, const std::vector<std::string>& available,
                                       const std::string& file,
                                       int line, const std::string& where);

/// The most samples one map may have: at ~10 M samples/s on a workstation 1e12 is a day of compute and
/// tens of terabytes of output; more is a mistake (a resolution's product) or needs splitting into maps.
inline constexpr std::uint64_t kMaxSamples = 1000000000000ull;

/// The grid's sample count with overflow-checked products; InputError (at `where`, naming the product)
/// beyond kMaxSamples or on overflow.
std::uint64_t checked_sample_count(const PositionGrid& g, const std::string& file, int line, const std::string& where);

/// A checked range: lo < hi and n >= 1 (InputError otherwise, at `where`).
Range make_range(double lo, double hi, long n, const std::string& file, int line, const std::string& where);

/// The maps of a scenario's `sweep:` section (InputError with file, line and field on any problem).
std::vector<MapSpec> parse_sweep_section(const YamlSection& sweep, const Scenario& sc);

/// A look-at target: "centroid", "circumcentre" or [x, y, z].
Vec3 parse_target(const YamlSection& s, const std::string& key, const Scenario& sc);

/// In-plane unit basis (e1 towards the first point, e2 = axis × e1) around the cylinder's axis.
void cylinder_basis(const Scenario& sc, Vec3& axis, Vec3& e1, Vec3& e2);

}  // namespace vsing::map
