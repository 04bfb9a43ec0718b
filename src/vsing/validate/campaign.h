// A validation campaign (the scenario's `validate:` section): a region of start poses, an orientation
// policy, a count and a seed, the desired pose, and named controllers; and the deterministic start poses.
// docs/scenario.md documents the schema.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "vsing/core/cylinder.h"
#include "vsing/core/pose.h"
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
  // Shell around the singularity cylinder: signed distance d (ρ = r + d) uniform in [d_lo, d_hi], height
  // along the axis (from the circumcentre) uniform in [h_lo, h_hi], azimuth uniform in [az_lo, az_hi] (rad).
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
  Cylinder cylinder;
  std::vector<ControllerGrid> grids;  ///< controllers with `grid:` or `variants: true` (their cells are controllers)
  FrontierSpec frontier;
  std::vector<SearchSpec> searches;   ///< controllers with `search:` (search.h; they are not campaign controllers)
  /// Parses a controller mapping as the campaign's controllers are (the scenario's camera, the desired pose);
  /// frontier bisections and searches build their probes with it. Throws InputError at the mapping.
  std::function<servo::ControllerConfig(const YamlSection&)> make_controller;

  long runs() const { return count * static_cast<long>(controllers.size()); }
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
