// Pose sets, orientation policies and the `sweep:` section.
#include "vsing/map/map_spec.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "vsing/config/schema_yaml.h"
#include "vsing/core/format_number.h"
#include "vsing/io/pose_csv.h"
#include "vsing/io/pose_io.h"
#include "vsing/config/scenario.h"

namespace vsing::map {

namespace {
constexpr double kDeg = M_PI / 180.0;


std::vector<long> parse_resolution(const YamlSection& m, std::size_t axes, long fallback) {
  std::vector<long> res(axes, fallback);
  if (!m.has("resolution")) return res;
  const YamlSection r = m.child("resolution");
  std::vector<double> v = r.is_scalar() ? std::vector<double>{r.as_number()} : r.as_numbers();
  if (v.size() == 1) v.assign(axes, v[0]);
  if (v.size() != axes) r.fail("expected one resolution or " + std::to_string(axes) + " (one per axis)");
  for (std::size_t i = 0; i < axes; ++i) {
    if (!(v[i] >= 1) || v[i] != std::floor(v[i]) || v[i] > 1e9)
      r.fail("expected integer resolutions in [1, 1e9], found " + format_number(v[i]));
    res[i] = static_cast<long>(v[i]);
  }
  return res;
}

std::vector<double> parse_pair_or_value(const YamlSection& m, const std::string& key) {
  const YamlSection r = m.child(key);
  if (r.is_scalar()) return {r.as_number(), r.as_number()};
  const auto v = r.as_numbers();
  if (v.size() != 2) r.fail("expected [lo, hi] or a single value");
  return v;
}
}  // namespace

std::uint64_t checked_sample_count(const PositionGrid& g, const std::string& file, int line, const std::string& where) {
  std::uint64_t n = 1;
  std::string product;
  auto times = [&](long k) {
    product += (product.empty() ? "" : " × ") + std::to_string(k);
    if (k < 1 || __builtin_mul_overflow(n, static_cast<std::uint64_t>(k), &n)) n = UINT64_MAX;
  };
  switch (g.kind) {
    case GridKind::Plane: times(g.a.n), times(g.b.n); break;
    case GridKind::Box:
    case GridKind::Cylindrical: times(g.a.n), times(g.b.n), times(g.c.n); break;
    case GridKind::List: n = g.list.size(), product = std::to_string(n); break;
  }
  if (n > kMaxSamples) {
    std::ostringstream msg;
    msg << "the map has " << product << " = "
        << (n == UINT64_MAX ? std::string("more than 2^64 (overflow)") : std::to_string(n)) << " samples, expected at most "
        << "1e12: split the extent into several maps (each of at most 1e12 samples), or lower the resolution";
    throw InputError(file, line, where, msg.str());
  }
  return n;
}

Range make_range(double lo, double hi, long n, const std::string& file, int line, const std::string& where) {
  if (n < 1) throw InputError(file, line, where, "resolution must be >= 1, found " + std::to_string(n));
  if (!std::isfinite(lo) || !std::isfinite(hi)) throw InputError(file, line, where, "range bounds must be finite");
  if (!(std::abs(lo) <= kMaxCoordinate) || !(std::abs(hi) <= kMaxCoordinate)) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "range [" << lo << ", " << hi << "] is out of the supported scale: expected bounds within ±1e12";
    throw InputError(file, line, where, msg.str());
  }
  if (hi < lo)
    throw InputError(file, line, where, "inverted range [" + format_number(lo) + ", " + format_number(hi) + "]: expected lo < hi");
  if (hi == lo && n > 1)
    throw InputError(file, line, where, "empty range [" + format_number(lo) + ", " + format_number(hi) + "] with " +
                                            std::to_string(n) + " samples: expected lo < hi");
  return Range{lo, hi, n};
}

std::uint64_t PositionGrid::size() const {
  switch (kind) {
    case GridKind::Plane: return static_cast<std::uint64_t>(a.n) * static_cast<std::uint64_t>(b.n);
    case GridKind::Box:
    case GridKind::Cylindrical:
      return static_cast<std::uint64_t>(a.n) * static_cast<std::uint64_t>(b.n) * static_cast<std::uint64_t>(c.n);
    case GridKind::List: return list.size();
  }
  return 0;
}

Vec2 PositionGrid::plane_uv(std::uint64_t index) const {
  const auto na = static_cast<std::uint64_t>(a.n);
  return Vec2(a.at(static_cast<long>(index % na)), b.at(static_cast<long>(index / na)));
}

Vec3 PositionGrid::position(std::uint64_t index) const {
  switch (kind) {
    case GridKind::Plane: {
      const Vec2 uv = plane_uv(index);
      return origin + uv.x() * e_u + uv.y() * e_v;
    }
    case GridKind::Box:
    case GridKind::Cylindrical: {
      const auto na = static_cast<std::uint64_t>(a.n), nb = static_cast<std::uint64_t>(b.n);
      const double p = a.at(static_cast<long>(index % na)), q = b.at(static_cast<long>((index / na) % nb)),
                   r = c.at(static_cast<long>(index / (na * nb)));
      if (kind == GridKind::Box) return Vec3(p, q, r);
      return origin + r * axis + p * (std::cos(q) * e1 + std::sin(q) * e2);
    }
    case GridKind::List: return list[index].w_c;
  }
  return Vec3::Zero();
}

std::string orientation_policy_name(OrientationKind k) {
  switch (k) {
    case OrientationKind::LookAt: return "look_at";
    case OrientationKind::Fixed: return "fixed";
    case OrientationKind::Cone: return "cone";
    case OrientationKind::File: return "file";
  }
  return "look_at";
}

OrientationKind parse_orientation_policy(const std::string& name) {
  for (OrientationKind k : {OrientationKind::LookAt, OrientationKind::Fixed, OrientationKind::Cone, OrientationKind::File})
    if (name == orientation_policy_name(k)) return k;
  throw Error("expected look_at, fixed, cone or file, found '" + name + "'");
}

void MapSpec::check() const {
  auto bad = [](const std::string& field, const std::string& message) { throw InputError("", 0, field, message); };
  if (name.empty()) bad("name", "expected a non-empty name of letters, digits, '_' or '-'");
  for (char ch : name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-'))
      bad("name", "expected letters, digits, '_' or '-', found '" + name + "'");
  auto range = [](const Range& r, const char* key) { (void)make_range(r.lo, r.hi, r.n, "", 0, key); };
  const PositionGrid& g = grid;
  switch (g.kind) {
    case GridKind::Plane:
      range(g.a, "u"), range(g.b, "v");
      if (!(std::abs(g.e_u.norm() - 1) <= 1e-9)) bad("u_axis", "expected a unit vector");
      if (!(std::abs(g.e_v.norm() - 1) <= 1e-9)) bad("v_axis", "expected a unit vector");
      if (g.e_u.cross(g.e_v).norm() < 1e-9) bad("v_axis", "plane axes must not be parallel");
      break;
    case GridKind::Box: range(g.a, "x"), range(g.b, "y"), range(g.c, "z"); break;
    case GridKind::Cylindrical:
      range(g.a, "r"), range(g.b, "theta_deg"), range(g.c, "z");
      if (g.a.lo < 0) bad("r", "radii must be >= 0");
      if (!(g.b.hi - g.b.lo <= 2 * M_PI + 1e-12)) bad("theta_deg", "expected a span of at most 360 degrees");
      break;
    case GridKind::List:
      if (g.list.empty()) bad("poses_file", "expected a list of at least one pose");
      break;
  }
  (void)checked_sample_count(g, "", 0, "resolution");
  config::check_bounds(*this);  // singular_threshold, chunk_size, orientation.count, orientation.seed
  const OrientationPolicy& o = orientation;
  if (o.kind == OrientationKind::Cone && !(o.half_angle >= 0 && o.half_angle < 0.5 * M_PI))
    bad("orientation.half_angle_deg", "expected an angle in [0, 90) degrees");
  if (o.kind == OrientationKind::Fixed &&
      !((o.w_R_c.transpose() * o.w_R_c - Mat3::Identity()).norm() <= 1e-9 && o.w_R_c.determinant() > 0))
    bad("orientation.quaternion", "expected a rotation (w_R_c orthonormal, det +1)");
  if (fields.empty()) bad("fields", "expected at least one field");
}

std::vector<std::string> select_fields(const std::vector<std::string>& requested, const std::vector<std::string>& available,
                                       const std::string& file, int line, const std::string& where) {
  if (requested.empty()) return available;
  std::vector<bool> take(available.size(), false);
  auto has = [&](const std::string& n) { return std::find(available.begin(), available.end(), n) != available.end(); };
  for (const std::string& asked : requested) {
    // One name per quantity: sigma_6 / sigma_1 (the spectrum's index, as `vsing eval` numbers it) are aliases of a
    // map's sigma_min / sigma_max (not in a cone map, whose fields are aggregates such as sigma_min_min): the
    // message names what the user wrote, never the alias.
    std::string r = asked;
    if (r == "sigma_6" && has("sigma_min")) r = "sigma_min";
    if (r == "sigma_1" && has("sigma_max")) r = "sigma_max";
    bool found = false;
    for (std::size_t i = 0; i < available.size(); ++i)
      if (available[i] == r) take[i] = found = true;
    if (!found) {
      // A cone map records orientation-dependent metrics as aggregates (n_valid is its own field): only there
      // are "sigma_min_min, ..." the asked name aggregated over orientations; elsewhere they are other fields
      // whose names start alike (lambda_min -> lambda_min_F).
      const bool cone = has("n_valid");
      std::string list, close;
      for (const auto& a : available) {
        list += (list.empty() ? "" : ", ") + a;
        if (a.rfind(asked + "_", 0) == 0) close += (close.empty() ? "" : ", ") + a;
      }
      std::string hint;
      if (!close.empty())
        hint = cone ? " (this map has it aggregated over orientations: " + close + ")" : " (did you mean " + close + "?)";
      throw InputError(file, line, where, "unknown metric '" + asked + "'" + hint + "; available: " + list);
    }
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < available.size(); ++i)
    if (take[i]) out.push_back(available[i]);
  return out;
}

void cylinder_basis(const Scenario& sc, Vec3& axis, Vec3& e1, Vec3& e2) {
  const Cylinder cyl = sc.cylinder();
  axis = cyl.axis;
  if (axis.z() < 0) axis = -axis;  // "up" is +z for a table-top scene
  e1 = sc.points[0] - cyl.center;
  e1 = (e1 - axis * axis.dot(e1)).normalized();
  e2 = axis.cross(e1);
}

namespace {
// The keys of T but those in `drop` (a policy's or a grid type's allowed keys out of the schema's list).
template <class T>
std::vector<std::string> keys_but(const std::vector<std::string>& drop) {
  std::vector<std::string> out;
  for (const auto& k : config::keys_of<T>())
    if (std::find(drop.begin(), drop.end(), k) == drop.end()) out.push_back(k);
  return out;
}

OrientationPolicy parse_orientation(const YamlSection& m, const Scenario& sc, bool is_list) {
  OrientationPolicy o;
  o.target = sc.centroid();
  if (!m.has("orientation")) {
    if (is_list) o.kind = OrientationKind::File;
    return o;
  }
  const YamlSection s = m.child("orientation");
  // The schema's keys, the policy (look_at when not given, list maps included), count and seed.
  config::read_yaml(s, o);
  const OrientationKind p = o.kind;
  if (p == OrientationKind::LookAt || p == OrientationKind::Cone) {
    s.allow_only(keys_but<OrientationPolicy>({"quaternion"}));
    o.target = parse_look_target(s, "target", sc);
    o.roll = s.number("roll_deg", 0.0) * kDeg;
    if (p == OrientationKind::Cone) {
      if (s.has("half_angle_deg")) {
        const double a = s.number("half_angle_deg");
        if (!(a >= 0 && a < 90)) s.fail("half_angle_deg", "expected an angle in [0, 90) degrees");
        o.half_angle = a * kDeg;
      }
    } else if (s.has("count") || s.has("half_angle_deg") || s.has("seed")) {
      s.fail("count, half_angle_deg and seed belong to the 'cone' policy");
    }
  } else if (p == OrientationKind::Fixed) {
    s.allow_only({"policy", "quaternion"});
    const auto q = s.numbers("quaternion");
    if (q.size() != 4) s.fail("quaternion", "expected [qw, qx, qy, qz]");
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(std::abs(n - 1) <= 1e-6)) s.fail("quaternion", "expected a unit quaternion, norm is " + std::to_string(n));
    o.w_R_c = Pose::from_quaternion(Vec3::Zero(), q[0], q[1], q[2], q[3]).w_R_c;
  } else if (!is_list) {
    s.fail("policy", "'file' orientations need a map of type 'list'");
  }
  return o;
}

void check_sample_count(const PositionGrid& g, const YamlSection& m) {
  const int line = m.has("resolution") ? m.child("resolution").line() : m.line();
  checked_sample_count(g, m.file(), line, m.path() + ".resolution");
}

MapSpec parse_map(const YamlSection& m, const Scenario& sc, const SweepDefaults& defaults, std::size_t index) {
  MapSpec spec;
  spec.name = m.string("name", "map" + std::to_string(index + 1));
  if (spec.name.empty()) m.fail("name", "expected a non-empty name of letters, digits, '_' or '-'");
  for (char ch : spec.name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-'))
      m.fail("name", "expected letters, digits, '_' or '-', found '" + spec.name + "'");
  const std::string type = m.string("type");
  // Every type takes the keys of the schema but the other types' grid keys.
  const std::vector<std::string> grid_keys = {"height", "azimuth_deg", "origin", "u_axis", "v_axis", "extent",
                                              "resolution", "r", "theta_deg", "z", "poses_file", "pose_format"};
  const std::vector<std::string> own = type == "horizontal"    ? std::vector<std::string>{"height", "extent", "resolution"}
                                       : type == "vertical"    ? std::vector<std::string>{"azimuth_deg", "extent", "resolution"}
                                       : type == "plane"       ? std::vector<std::string>{"origin", "u_axis", "v_axis", "extent", "resolution"}
                                       : type == "box"         ? std::vector<std::string>{"extent", "resolution"}
                                       : type == "cylindrical" ? std::vector<std::string>{"r", "theta_deg", "z", "resolution"}
                                       : type == "list"        ? std::vector<std::string>{"poses_file", "pose_format"}
                                                               : std::vector<std::string>{};
  if (own.empty()) m.fail("type", "expected horizontal, vertical, plane, box, cylindrical or list, found '" + type + "'");
  std::vector<std::string> not_here = config::keys_of<MapSampling>();  // read_yaml adds them
  for (const auto& k : grid_keys)
    if (std::find(own.begin(), own.end(), k) == own.end()) not_here.push_back(k);
  // The section's singular_threshold, fov, chunk_size, overridden by the map's own (bounds from the schema);
  // the other keys of this type are read below.
  static_cast<MapSampling&>(spec) = defaults;
  config::read_yaml(m, static_cast<MapSampling&>(spec), keys_but<MapSpec>(not_here));
  PositionGrid& g = spec.grid;
  g.shape = type;
  const std::string f = m.file();
  auto extent = [&](std::size_t k) {
    const auto e = m.numbers("extent");
    if (e.size() != k) m.fail("extent", "expected " + std::to_string(k) + " numbers [lo, hi, ...]");
    return e;
  };
  const int eline = m.has("extent") ? m.child("extent").line() : m.line();
  const std::string ep = m.path() + ".extent";
  if (type == "horizontal" || type == "vertical" || type == "plane") {
    g.kind = GridKind::Plane;
    const auto e = extent(4);
    const auto res = parse_resolution(m, 2, 101);
    g.a = make_range(e[0], e[1], res[0], f, eline, ep + " (u)");
    g.b = make_range(e[2], e[3], res[1], f, eline, ep + " (v)");
    if (type == "horizontal") {
      const double h = m.number("height");
      if (!(std::abs(h) <= kMaxCoordinate)) m.fail("height", "out of the supported scale: expected |height| <= 1e12");
      g.origin = Vec3(0, 0, h);
    } else if (type == "vertical") {
      if (sc.points.size() != 3) m.fail("type", "a vertical slice through the cylinder's axis needs three points");
      Vec3 axis, e1, e2;
      cylinder_basis(sc, axis, e1, e2);
      const double az = m.number("azimuth_deg", 0.0) * kDeg;
      g.origin = sc.cylinder().center;
      g.e_u = std::cos(az) * e1 + std::sin(az) * e2;
      g.e_v = axis;
    } else {
      g.origin = m.vec3("origin");
      if (!(g.origin.cwiseAbs().maxCoeff() <= kMaxCoordinate)) m.fail("origin", "out of the supported scale: expected coordinates within ±1e12");
      g.e_u = m.vec3("u_axis");
      g.e_v = m.vec3("v_axis");
      if (!(g.e_u.norm() > 0) || !(g.e_v.norm() > 0)) m.fail("u_axis", "plane axes must be non-zero");
      g.e_u.normalize();
      g.e_v.normalize();
      if (g.e_u.cross(g.e_v).norm() < 1e-9) m.fail("v_axis", "plane axes must not be parallel");
    }
  } else if (type == "box") {
    g.kind = GridKind::Box;
    const auto e = extent(6);
    const auto res = parse_resolution(m, 3, 21);
    g.a = make_range(e[0], e[1], res[0], f, eline, ep + " (x)");
    g.b = make_range(e[2], e[3], res[1], f, eline, ep + " (y)");
    g.c = make_range(e[4], e[5], res[2], f, eline, ep + " (z)");
  } else if (type == "cylindrical") {
    if (sc.points.size() != 3) m.fail("type", "a cylindrical grid around the cylinder's axis needs three points");
    g.kind = GridKind::Cylindrical;
    cylinder_basis(sc, g.axis, g.e1, g.e2);
    g.origin = sc.cylinder().center;
    const auto res = parse_resolution(m, 3, 21);
    const auto r = parse_pair_or_value(m, "r");
    const auto t = m.has("theta_deg") ? parse_pair_or_value(m, "theta_deg") : std::vector<double>{0.0, 360.0};
    const auto z = parse_pair_or_value(m, "z");
    if (r[0] < 0) m.fail("r", "radii must be >= 0");
    if (!(t[1] - t[0] <= 360.0))
      m.fail("theta_deg", "expected a span of at most 360 degrees, found [" + std::to_string(t[0]) + ", " + std::to_string(t[1]) + "]");
    g.a = make_range(r[0], r[1], res[0], f, m.child("r").line(), m.path() + ".r");
    g.b = make_range(t[0] * kDeg, t[1] * kDeg, res[1], f, m.line(), m.path() + ".theta_deg");
    g.c = make_range(z[0], z[1], res[2], f, m.child("z").line(), m.path() + ".z");
  } else if (type == "list") {
    g.kind = GridKind::List;
    std::filesystem::path pf = m.string("poses_file");
    if (pf.is_relative() && !m.file().empty()) pf = std::filesystem::path(m.file()).parent_path() / pf;
    g.list_file = pf.string();
    const std::string fmt = m.string("pose_format", "auto");
    if (fmt != "auto" && !parse_pose_format(fmt))
      m.fail("pose_format", "expected one of " + pose_format_choices() + ", found '" + fmt + "'");
    for (const auto& r : read_pose_list(pf, fmt == "auto" ? std::nullopt : parse_pose_format(fmt)).poses)
      g.list.push_back(r.w_T_c);
    if (g.list.empty()) m.fail("poses_file", "the pose file '" + pf.string() + "' has no poses");
  } else {
    m.fail("type", "expected horizontal, vertical, plane, box, cylindrical or list, found '" + type + "'");
  }
  check_sample_count(g, m);
  spec.orientation = parse_orientation(m, sc, g.kind == GridKind::List);
  if (spec.fov && !sc.camera) m.fail("fov", "a field-of-view check needs the scenario's camera intrinsics ('camera:')");
  std::vector<std::string> req;
  int fline = m.line();
  if (m.has("fields")) {
    const YamlSection fs = m.child("fields");
    fline = fs.line();
    for (const auto& it : fs.items()) req.push_back(it.as_string());
  }
  const auto avail = available_fields(g, spec.orientation, spec.fov, static_cast<int>(sc.points.size()), true);
  spec.fields = select_fields(req, avail, f, fline, m.path() + ".fields");
  m.check([&] { spec.check(); });  // every check above was made at its key; this one guards the struct
  return spec;
}
}  // namespace

std::vector<MapSpec> parse_sweep_section(const YamlSection& sweep, const Scenario& sc) {
  SweepDefaults defaults;
  config::read_yaml(sweep, defaults);
  std::vector<MapSpec> maps;
  const auto items = sweep.child("maps").items();
  if (items.empty()) sweep.fail("maps", "expected at least one map");
  for (std::size_t i = 0; i < items.size(); ++i) {
    maps.push_back(parse_map(items[i], sc, defaults, i));
    for (std::size_t j = 0; j + 1 < maps.size(); ++j)
      if (maps[j].name == maps.back().name) items[i].fail("name", "two maps are named '" + maps.back().name + "'");
  }
  return maps;
}

}  // namespace vsing::map
