// The scenario: object points, noise, camera intrinsics and the evaluation poses, read from YAML with
// field-level validation. Sections of the other areas (sweep, reconstruct, servo, validate, temporal) are
// kept as YamlSections and parsed by those areas.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vsing/core/camera.h"
#include "vsing/core/cylinder.h"
#include "vsing/core/evaluate.h"
#include "vsing/core/fisher.h"
#include "vsing/core/metrics.h"
#include "vsing/core/pose.h"
#include "vsing/config/yaml_section.h"

namespace vsing {

struct NamedPose {
  std::string name;
  Pose w_T_c;
};

struct Scenario {
  std::string name = "scenario";
  std::string description;
  std::filesystem::path file;  ///< where it was read from (empty when built in code)
  Points3 points;
  NoiseModel noise;
  std::optional<Intrinsics> camera;
  double rank_rtol = kDefaultRankRtol;
  double z_min = 1e-9;
  std::vector<NamedPose> eval_poses;
  YamlSection root{YAML::Node(YAML::NodeType::Map), "", ""};

  /// The analytic cylinder; precondition points.size() == 3 (validated on load).
  Cylinder cylinder() const { return singularity_cylinder(points); }
  Vec3 centroid() const;
  /// The other areas' section (e.g. "sweep"), if present.
  std::optional<YamlSection> section(const std::string& key) const { return root.optional_child(key); }
  /// The scenario with every default filled and every pose explicit, as YAML text.
  std::string resolved_yaml() const;
};

/// The evaluation context of a scenario (points, S, the cylinder when n = 3, tolerances).
EvalContext make_eval_context(const Scenario& sc);

/// A look-at target at member `key` of s: 'centroid' (also when absent), 'circumcentre' (three points) or
/// [x, y, z]. Throws InputError.
Vec3 parse_look_target(const YamlSection& s, const std::string& key, const Scenario& sc);

/// A pose mapping: {centre, look_at, roll_deg} or {centre, quaternion: [qw, qx, qy, qz]} (w_R_c). With a
/// non-empty `role` ("start", "desired", ...), every point must be in front of the camera. Keys other than
/// these and `extra_keys` are errors. Throws InputError (file, line, field).
Pose parse_pose_section(const YamlSection& p, const Scenario& sc, const std::string& role = "",
                        const std::vector<std::string>& extra_keys = {});

/// Top-level keys a scenario may have.
const std::vector<std::string>& scenario_top_level_keys();

/// Reads and validates a scenario file. Throws InputError with file, line and field.
Scenario load_scenario(const std::filesystem::path& file);
Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name);
/// The same from a YAML node already in memory (e.g. built from a Python dict): the same validation.
Scenario parse_scenario_section(const YamlSection& root);

/// A scenario made from points alone (quick commands): uniform σ = sigma, no eval poses.
Scenario scenario_from_points(const Points3& points, const std::string& name, double sigma = 1.0);

/// The largest coordinate magnitude vsing accepts (points, grid extents, heights): beyond it products of
/// lengths (areas, 1/Z², det L) leave double's range and the answers would be overflow, not geometry.
inline constexpr double kMaxCoordinate = 1e12;
/// The most object points a scene may have (L is 2n × 6; checks over pairs of points are O(n²)). The servo
/// takes fewer (servo::kMaxServoPoints, servo/task.h: its tasks have a fixed number of rows).
inline constexpr std::size_t kMaxScenePoints = 1000;
/// The smallest extent of a scene of two or more points (their largest pairwise distance).
inline constexpr double kMinSceneExtent = 1e-12;

/// Checks the object points: every coordinate within ±kMaxCoordinate and an extent >= kMinSceneExtent
/// (out-of-range scale, named as such); then three distinct, non-collinear points for a three-point scene (n = 3), and
/// not all collinear for n > 3. Throws InputError at `where`.
void validate_points(const Points3& points, const std::string& file, int line, const std::string& where);

/// Path of the bundled default scenario: data_dir() / "scenarios/default.yaml".
std::filesystem::path default_scenario_path();
/// The data directory: $VSING_DATA_DIR; else, for an installed program, <prefix>/share/vsing/data beside its
/// <prefix>/bin (vsing::installed_dir, vsing/runtime/install_dir.h); else the source tree's data/ of the build.
std::filesystem::path data_dir();

/// A scenario bundled with vsing: a file data_dir()/scenarios/<name>.yaml.
struct BundledScenario {
  std::string name;                ///< the file's stem (what `vsing run NAME` takes)
  std::string description;         ///< its `description` key ("" when it has none)
  std::filesystem::path file;
};
/// The bundled scenarios, sorted by name. Each file's description is read from its YAML; a file that does not
/// parse is listed with the parser's message as its description (so that the list never hides a file).
/// `data` is the data directory (the Python package passes its own, vsing.data_dir()).
std::vector<BundledScenario> bundled_scenarios(const std::filesystem::path& data = data_dir());
/// The file a scenario argument names: an existing file as given; else a bare name (no '/' or '\\', not
/// ending in .yaml or .yml) names the bundled data_dir()/scenarios/<name>.yaml. A bare name with no such
/// file is an InputError at `where` listing the bundled names and their directory; a path (with a separator
/// or a YAML extension) is returned as given, for load_scenario to report ("no such file").
std::filesystem::path resolve_scenario(const std::string& name_or_file, const std::string& where = "SCENARIO",
                                       const std::filesystem::path& data = data_dir());

}  // namespace vsing
