// What a singularity map samples: a set of camera centres (planar slices, 3D boxes, cylindrical grids, pose
// lists), an orientation policy at each centre, the fields to record, and their parsing from a scenario's
// `sweep:` section with field-level errors (its JSON: map_spec_json.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vsing/config/schema.h"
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
/// A policy's name in scenarios and JSON: look_at, fixed, cone, file.
std::string orientation_policy_name(OrientationKind k);
/// The policy of a name; vsing::Error naming the four otherwise.
OrientationKind parse_orientation_policy(const std::string& name);

/// A map's `orientation:` mapping. Its schema lists every key of every policy; which keys a policy takes
/// (and the angles in degrees, the target, the quaternion) is the hand code of parse_sweep_section.
struct OrientationPolicy {
  OrientationKind kind = OrientationKind::LookAt;
  Vec3 target = Vec3::Zero();  ///< LookAt / Cone
  double roll = 0;             ///< radians, about the optical axis
  Mat3 w_R_c = Mat3::Identity();  ///< Fixed
  int count = 8;               ///< Cone: K orientations per centre
  double half_angle = 10.0 * (M_PI / 180.0);  ///< Cone: radians (10°)
  std::uint64_t seed = 1;      ///< Cone

  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.choice("policy", o.kind,
             config::choices({OrientationKind::LookAt, OrientationKind::Fixed, OrientationKind::Cone, OrientationKind::File},
                             &orientation_policy_name, &parse_orientation_policy),
             "look_at: towards `target`; fixed: one w_R_c at every sample; cone: K seeded directions uniform in the "
             "cone around the look-at direction, the map records min / max / mean over them; file: the pose "
             "file's (list maps only, and their default)");
    v.custom("target", "point or name", "look_at, cone: `centroid` (default), `circumcentre` (three points) or [x, y, z]");
    v.custom("roll_deg", "number", "look_at, cone: roll about the optical axis, degrees (0)");
    v.custom("quaternion", "[qw, qx, qy, qz]", "fixed (required): the unit quaternion of w_R_c, the same at every sample");
    v.integer("count", o.count, config::in_range(1, 100000), "", "cone: K orientations per centre");
    v.custom("half_angle_deg", "number", "cone: the cone's half angle in degrees, in [0, 90) (10)");
    v.integer("seed", o.seed, config::at_least(0), "", "cone: seed of the K directions");
  }
};

/// The keys a map shares with the `sweep:` section, whose values are every map's defaults: declared once
/// for both (MapSpec and SweepDefaults derive from it).
struct MapSampling {
  double singular_threshold = 1e-3; ///< `singular` = σ_min/σ_max below this
  bool fov = false;                 ///< `valid` also requires every point inside the image
  std::uint64_t chunk_size = 16384;

  /// The threshold alone (a map's summary records it too).
  template <class Self, class V>
  static void threshold_schema(Self& o, V& v) {
    v.number("singular_threshold", o.singular_threshold, config::above_up_to(0, 1), "",
             "a sample is singular when σ_min/σ_max is below it (the ratio is at most 1)");
  }
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    threshold_schema(o, v);
    v.flag("fov", o.fov, "`valid` also needs every point inside the image (needs `camera`)");
    // The chunk size bounds the memory (one chunk per worker): at most 4 Mi samples.
    v.integer("chunk_size", o.chunk_size, config::in_range(1, 1 << 22), "samples",
              "samples per chunk; part of the sweep's identity for resuming");
  }
};

/// One named map.
struct MapSpec : MapSampling {
  std::string name = "map";
  PositionGrid grid;
  OrientationPolicy orientation;
  std::vector<std::string> fields;  ///< selected fields (all available ones when the user gave none)

  /// The keys of a map (`sweep.maps[]`). The grid's keys are read by hand (ranges, extents, a pose file):
  /// declared here for the allowed keys and the docs; which type takes which is parse_sweep_section's.
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.custom("name", "text", "letters, digits, `_`, `-`: the output file stem (default `map1`, `map2`, … by position)");
    v.custom("type", "choice", "`horizontal`, `vertical`, `plane`, `box`, `cylindrical` or `list` (required)");
    v.section("orientation", o.orientation, "the orientation policy, below (`look_at` the centroid; `file` for list maps)");
    v.custom("fields", "list of names", "a subset of the fields to record ([conventions.md](conventions.md); default all)");
    MapSampling::schema(o, v);
    v.custom("height", "number", "horizontal (required): z of the plane");
    v.custom("azimuth_deg", "number",
             "vertical: the plane through the cylinder's axis, towards the first point rotated by this, degrees (0); three points only");
    v.custom("origin", "[x, y, z]", "plane (required): the plane's origin");
    v.custom("u_axis", "[x, y, z]", "plane (required): first in-plane axis (non-zero; normalized)");
    v.custom("v_axis", "[x, y, z]", "plane (required): second in-plane axis (non-zero, not parallel to `u_axis`; normalized)");
    v.custom("extent", "list of numbers",
             "horizontal `[x_lo, x_hi, y_lo, y_hi]`, vertical `[u_lo, u_hi, h_lo, h_hi]` (radial, height), plane "
             "`[u_lo, u_hi, v_lo, v_hi]`, box `[x_lo, x_hi, y_lo, y_hi, z_lo, z_hi]` (required)");
    v.custom("resolution", "integer or list",
             "samples per axis: N or one per axis (planes [nu, nv], 101; box [nx, ny, nz], cylindrical [nr, ntheta, nz], 21)");
    v.custom("r", "[lo, hi] or a number", "cylindrical (required): radii around the cylinder's axis, >= 0; three points only");
    v.custom("theta_deg", "[lo, hi] or a number", "cylindrical: azimuths in degrees, a span of at most 360 ([0, 360])");
    v.custom("z", "[lo, hi] or a number", "cylindrical (required): heights along the axis from the circumcentre");
    v.custom("poses_file", "path", "list (required): a pose list, relative to the scenario");
    v.custom("pose_format", "choice",
             "list: `auto` (by extension), `csv`, `tum`, `kitti`, `visp-matrix` or `visp-pose` "
             "([conventions.md](conventions.md#pose-lists)) (auto)");
  }

  /// Throws InputError("", 0, field, message) for the first bad member, `field` being its scenario key:
  /// name (letters, digits, '_', '-'), the grid's ranges (u, v | x, y, z | r, theta_deg, z: finite, lo <= hi,
  /// n >= 1; r >= 0; a span of at most 360°), u_axis / v_axis (unit, not parallel), poses_file (a list with
  /// poses), resolution (at most kMaxSamples samples), the schema's bounds (singular_threshold, chunk_size,
  /// orientation.count, orientation.seed), orientation.half_angle_deg ([0, 90)), orientation.quaternion (a
  /// rotation), fields (at least one). parse_sweep_section re-throws it at the map's line; run_map runs it
  /// first.
  void check() const;
  // Its JSON (everything that determines the bytes of the outputs, for resume/merge checks and
  // provenance): map_spec_json.h.
};

/// The `sweep:` section's own keys: the maps' defaults and the list of maps.
struct SweepDefaults : MapSampling {
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    MapSampling::schema(o, v);
    v.custom("maps", "list of mappings", "the maps, below (at least one; unique names)");
  }
};

/// Every field a map of this policy can record for n points, in output order (see docs/conventions.md); with
/// `with_distance` the distance to the singular set under distance_field(n).
std::vector<std::string> available_fields(const PositionGrid& grid, const OrientationPolicy& o, bool with_fov, int n,
                                          bool with_distance);

/// The map field of the distance to the singular set: "cyl_distance" (three points: signed, to the cylinder)
/// or "singular_distance" (n >= 4: to the nearest exact singular centre; NaN when the set is empty).
const char* distance_field(int n);

/// Resolves the user's field names (aliases sigma_6 → sigma_min, sigma_1 → sigma_max) into output order.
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
