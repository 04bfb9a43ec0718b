// The JSON of a map spec.
#include "vsing/map/map_spec_json.h"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "vsing/config/schema_json.h"

namespace vsing::map {

namespace {
nlohmann::json vec_json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json range_json(const Range& r) { return {{"lo", r.lo}, {"hi", r.hi}, {"n", r.n}}; }

std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}
}  // namespace

nlohmann::json to_json(const MapSpec& spec) {
  const PositionGrid& grid = spec.grid;
  const OrientationPolicy& orientation = spec.orientation;
  nlohmann::json g;
  g["shape"] = grid.shape;
  g["samples"] = grid.size();
  switch (grid.kind) {
    case GridKind::Plane:
      g["origin"] = vec_json(grid.origin), g["u_axis"] = vec_json(grid.e_u), g["v_axis"] = vec_json(grid.e_v);
      g["u"] = range_json(grid.a), g["v"] = range_json(grid.b);
      break;
    case GridKind::Box: g["x"] = range_json(grid.a), g["y"] = range_json(grid.b), g["z"] = range_json(grid.c); break;
    case GridKind::Cylindrical:
      g["centre"] = vec_json(grid.origin), g["axis"] = vec_json(grid.axis), g["e1"] = vec_json(grid.e1);
      g["r"] = range_json(grid.a), g["theta_rad"] = range_json(grid.b), g["z"] = range_json(grid.c);
      break;
    case GridKind::List: {
      g["poses_file"] = grid.list_file;
      std::uint64_t h = 1469598103934665603ull;
      for (const auto& p : grid.list) {
        h = fnv1a(p.w_c.data(), sizeof(double) * 3, h);
        h = fnv1a(p.w_R_c.data(), sizeof(double) * 9, h);
      }
      g["poses_hash"] = std::to_string(h);
      break;
    }
  }
  nlohmann::json o;
  // The orientation by policy, in radians (its keys differ from the scenario's degrees): by hand.
  o["policy"] = orientation_policy_name(orientation.kind);
  if (orientation.kind == OrientationKind::LookAt || orientation.kind == OrientationKind::Cone) {
    o["target"] = vec_json(orientation.target);
    o["roll_rad"] = orientation.roll;
  }
  if (orientation.kind == OrientationKind::Fixed) {
    const Eigen::Quaterniond q(orientation.w_R_c);
    o["quaternion"] = {q.w(), q.x(), q.y(), q.z()};
  }
  if (orientation.kind == OrientationKind::Cone) {
    o["count"] = orientation.count;
    o["half_angle_rad"] = orientation.half_angle;
    o["seed"] = orientation.seed;
  }
  nlohmann::json j = config::to_json(spec);  // the schema's: singular_threshold, fov, chunk_size
  j["name"] = spec.name;
  j["grid"] = g;
  j["orientation"] = o;
  j["fields"] = spec.fields;
  return j;
}

}  // namespace vsing::map
