// A validation campaign (the scenario's `validate:` section): a region of start poses, an orientation
// policy, a count and a seed, the desired pose, and named controllers; and the deterministic start poses.
// docs/scenario.md documents the schema.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "vsing/core/pose.h"
#include "vsing/core/singular_locus.h"
#include "vsing/servo/simulate.h"
#include "vsing/validate/grid.h"

namespace vsing {
struct Scenario;
}  // namespace vsing

namespace vsing::validate {

/// Counter-based random numbers: every draw is a pure function of (seed, run index, stream, k), so any
/// run of a campaign can be recomputed alone, in any order, on any thread (SplitMix64 finalizer).
std::uint64_t mix64(std::uint64_t x);
/// Uniform in [0, 1) from the 53 high bits of mix64 of the combined key.
double uniform01(std::uint64_t seed, std::uint64_t index, std::uint64_t stream, std::uint64_t k);
/// Standard normal (Box–Muller on two counter-based uniforms).
double gaussian(std::uint64_t seed, std::uint64_t index, std::uint64_t stream, std::uint64_t k);

enum class RegionKind { Box, Shell, List };

struct StartRegion {
  RegionKind kind = RegionKind::Shell;
  // Box: camera centres uniform in [lo, hi].
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  // Shell around the singular set. The cylinder (three points): signed distance d (ρ = r + d) uniform in
  // [d_lo, d_hi], height along the axis (from the circumcentre) uniform in [h_lo, h_hi], azimuth uniform in
  // [az_lo, az_hi] (rad). Isolated centres (n >= 4): start i around admissible centre i mod K, at a distance
  // uniform in [d_lo, d_hi] (>= 0) in a uniformly random direction.
  double d_lo = 0, d_hi = 0, h_lo = 0, h_hi = 0, az_lo = 0, az_hi = 2 * M_PI;
  // List: explicit start poses (count = their number; the orientation policy is not applied).
  std::vector<Pose> poses;
};

/// How a start's camera is turned: looking at `target`, then by a seeded random rotation of std. dev.
/// `jitter_rad` about each camera axis; one orientation per start (not map::OrientationPolicy, which sets a
/// map's K orientations per centre: look-at, fixed or a cone).
struct StartOrientation {
  Vec3 target = Vec3::Zero();   ///< look-at target (world)
  double jitter_rad = 0.0;      ///< std. dev. of a random rotation about each camera axis (seeded)
};

struct NamedController {
  std::string name;
  servo::ControllerConfig config;
  int grid = -1;  ///< index in Campaign::grids when this controller is a grid cell
};

struct PoseCheckSpec {
  bool enabled = true;
  int runs = 2;          ///< the first `runs` starts of each checked controller
  std::vector<std::string> controllers;  ///< empty: the first controller
  int samples = 200;     ///< Monte Carlo samples per checked step
  int stride = 25;       ///< every stride-th logged step
  double sigma = 1e-3;   ///< image noise (normalized units, isotropic)
  int iterations = 20;   ///< Gauss–Newton iterations at most
  std::string file;      ///< where `samples` was given (for check_pose_check_memory's message)
  int samples_line = 0;
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.flag("enabled", o.enabled, "check the pose estimates against the Cramér–Rao bound");
    v.integer("runs", o.runs, config::at_least(0), "", "the first runs of each checked controller");
    v.custom("controllers", "list of names", "the checked controllers (absent: the first one)");
    v.integer("samples", o.samples, config::in_range(10, 2147483647), "", "Monte Carlo samples per checked step");
    v.integer("stride", o.stride, config::at_least(1), "", "every stride-th logged step");
    v.number("sigma", o.sigma, config::greater_than(0), "normalized image units", "image noise of the samples (isotropic)");
    v.integer("iterations", o.iterations, config::at_least(1), "", "Gauss–Newton iterations at most");
  }
};

struct Campaign {
  std::string file;      ///< the scenario file (for messages)
  StartRegion region;
  StartOrientation orientation;
  long count = 0;        ///< starts per controller
  std::uint64_t seed = 1;
  servo::SimConfig sim;  ///< points, S, camera, desired pose, dt, duration, threshold (controller unset)
  std::vector<NamedController> controllers;
  int block_size = 64;   ///< runs per persisted block (resume unit)
  int cloud_stride = 10; ///< every cloud_stride-th step of a trajectory goes to the point cloud
  int bootstrap = 1000;  ///< bootstrap resamples of the aggregate table
  PoseCheckSpec pose_check;
  /// The singular set the runs are measured against (the cylinder for three points, else the exact centres).
  SingularLocus singular;
  /// Isolated centres a shell is drawn around: the admissible ones (a camera there can see every point).
  std::vector<Vec3> shell_centres;
  /// The length that scales clearance (probe.h): the cylinder's radius, or the largest distance from the
  /// points' centroid to a point (n >= 4).
  double distance_scale = 1;
  std::vector<ControllerGrid> grids;  ///< controllers with `grid:` or `variants: true` (their cells are controllers)
  FrontierSpec frontier;
  std::vector<SearchSpec> searches;   ///< controllers with `search:` (search.h; they are not campaign controllers)
  /// Parses a controller mapping as the campaign's controllers are (the scenario's camera, the desired pose);
  /// frontier bisections and searches build their probes with it. Throws InputError at the mapping.
  std::function<servo::ControllerConfig(const YamlSection&)> make_controller;

  long runs() const { return count * static_cast<long>(controllers.size()); }

  /// The keys of the scenario's `validate` section.
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.integer("seed", o.seed, config::at_least(0), "", "seed of the starts (and of the bootstrap)");
    v.custom("count", "integer in [1, 100000000]", "starts per controller (a list region: as many as its poses)");
    v.custom("region", "mapping", "where the starts are drawn: kind box, shell (around the singular set) or list");
    v.custom("orientation", "mapping", "look_at: the starts' target (centroid, circumcentre or [x, y, z]); jitter_deg");
    v.custom("desired", "pose", "the pose whose image is p*");
    servo::SimConfig::loop_schema(o.sim, v);
    v.custom("controllers", "list of mappings", "name, controller and optionally variants, grid or search");
    v.integer("block_size", o.block_size, config::in_range(1, 1000000), "", "runs per persisted block (the resume unit)");
    v.integer("cloud_stride", o.cloud_stride, config::at_least(0), "", "every cloud_stride-th step to the trajectory cloud (0: none)");
    v.integer("bootstrap", o.bootstrap, config::in_range(0, 100000), "", "bootstrap resamples of the aggregate table");
    v.section("pose_check", o.pose_check, "the Cramér–Rao check of pose estimates along trajectories");
    v.section("frontier", o.frontier, "the smallest value of an axis that avoids the singular set and still succeeds");
  }
};

/// Reads sc.section("validate"). Throws InputError (file, line, field) on bad input: unknown keys, an empty
/// or inverted region, a start with a point behind the camera, no controllers, duplicate names, ...
/// Returns a campaign with count == 0 when the scenario has no validate section.
Campaign parse_campaign(const Scenario& sc);

/// Start pose `i` (0 ≤ i < count), identical for every controller (paired comparisons). Pure function of
/// (campaign, i). Throws GeometryError when no look-at pose with every point in front is found.
Pose start_pose(const Campaign& c, long i);

/// The resolved campaign (every default filled) as JSON: also the fingerprint of persisted blocks.
std::string campaign_fingerprint(const Campaign& c);

}  // namespace vsing::validate
