// Scenario loading and validation.
#include "vsing/config/scenario.h"

#include "vsing/singular/singular_set.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "vsing/core/format_number.h"
#include "vsing/core/noise_range.h"
#include "vsing/runtime/install_dir.h"
#include "vsing/io/pose_csv.h"

#ifndef VSING_SOURCE_DATA_DIR
#define VSING_SOURCE_DATA_DIR "data"
#endif

namespace vsing {

namespace {
constexpr double kDeg = M_PI / 180.0;

void parse_eval(const YamlSection& e, Scenario& sc) {
  e.allow_only({"rank_rtol", "z_min", "poses", "cylinder_probe"});
  sc.rank_rtol = e.positive("rank_rtol", sc.rank_rtol);
  sc.z_min = e.positive("z_min", sc.z_min);
  if (auto ps = e.optional_child("poses")) {
    for (const auto& p : ps->items()) {
      sc.eval_poses.push_back({p.string("name", "pose" + std::to_string(sc.eval_poses.size() + 1)), parse_pose_section(p, sc, "", {"name"})});
    }
  }
  if (auto cp = e.optional_child("cylinder_probe")) {
    cp->allow_only({"height", "distances", "azimuths", "look_at"});
    if (sc.points.size() != 3) cp->fail("a cylinder probe needs exactly three points");
    const Cylinder cyl = sc.cylinder();
    const double h = cp->number("height");
    const auto dists = cp->numbers("distances");
    const long naz = cp->integer("azimuths", 4);
    if (naz < 1 || naz > 100000) cp->fail("azimuths", "expected an integer in [1, 100000]");
    if (static_cast<double>(naz) * static_cast<double>(dists.size()) > 1e6)
      cp->fail("distances", std::to_string(naz) + " azimuths × " + std::to_string(dists.size()) +
                                " distances make more than 1e6 probe poses, expected at most 1e6 (use a sweep for dense sampling)");
    const Vec3 target = parse_look_target(*cp, "look_at", sc);
    // An in-plane basis (e1, e2) of the triangle: e1 towards the first point.
    Vec3 e1 = sc.points[0] - cyl.center;
    e1 = (e1 - cyl.axis * cyl.axis.dot(e1)).normalized();
    const Vec3 e2 = cyl.axis.cross(e1);
    for (long k = 0; k < naz; ++k) {
      const double phi = 2 * M_PI * (k + 0.5) / naz;
      for (double d : dists) {
        const double rho = cyl.radius + d;
        if (rho < 0) cp->fail("distances", "distance " + format_number(d) + " is inside the axis (radius " + format_number(cyl.radius) + ")");
        const Vec3 c = cyl.center + h * cyl.axis + rho * (std::cos(phi) * e1 + std::sin(phi) * e2);
        if ((target - c).norm() < 1e-12) cp->fail("look_at", "the look-at target coincides with a probe centre");
        std::ostringstream name;
        name.precision(6);
        name << "probe_az" << k << "_d" << d;
        sc.eval_poses.push_back({name.str(), look_at(c, target)});
      }
    }
  }
}

void parse_noise(const YamlSection& s, Scenario& sc) {
  const int n = static_cast<int>(sc.points.size());
  s.allow_only({"sigma", "sigma_px", "sigma_x", "sigma_y"});
  const int kinds = s.has("sigma") + s.has("sigma_px") + (s.has("sigma_x") || s.has("sigma_y"));
  if (kinds > 1) s.fail("give one of sigma, sigma_px (with camera), or sigma_x and sigma_y");
  if (s.has("sigma_px")) {
    if (!sc.camera) s.fail("sigma_px", "pixel noise needs the camera intrinsics (a 'camera' section)");
    const double px = s.positive("sigma_px", 1.0);
    s.check([&] {
      try {
        sc.noise = NoiseModel::from_pixels(n, px, sc.camera->fx, sc.camera->fy);
      } catch (const Error& e) {
        throw InputError("", 0, "sigma_px", e.what());
      }
    });
  } else if (s.has("sigma_x") || s.has("sigma_y")) {
    const auto sx = s.numbers("sigma_x"), sy = s.numbers("sigma_y");
    if (static_cast<int>(sx.size()) != n || static_cast<int>(sy.size()) != n)
      s.fail("expected sigma_x and sigma_y with one value per point (" + std::to_string(n) + ")");
    sc.noise.sigma_x = Eigen::Map<const VecX>(sx.data(), n);
    sc.noise.sigma_y = Eigen::Map<const VecX>(sy.data(), n);
    for (int i = 0; i < n; ++i)
      if (!noise_sigma_ok(sc.noise.sigma_x[i]) || !noise_sigma_ok(sc.noise.sigma_y[i]))
        s.fail(noise_sigma_ok(sc.noise.sigma_x[i]) ? "sigma_y" : "sigma_x",
               std::string(kNoiseSigmaExpected) + ", found " +
                   format_number(noise_sigma_ok(sc.noise.sigma_x[i]) ? sc.noise.sigma_y[i] : sc.noise.sigma_x[i]) +
                   " for point " + std::to_string(i + 1));
  } else {
    const double sigma = s.number("sigma", 1.0);
    if (!noise_sigma_ok(sigma)) s.fail("sigma", std::string(kNoiseSigmaExpected) + ", found " + format_number(sigma));
    sc.noise = NoiseModel::uniform(n, sigma);
  }
}
}  // namespace

Vec3 parse_look_target(const YamlSection& s, const std::string& key, const Scenario& sc) {
  if (!s.has(key)) return sc.centroid();
  const YamlSection t = s.child(key);
  if (t.is_scalar()) {
    const std::string name = t.as_string();
    if (name == "centroid") return sc.centroid();
    if (name == "circumcentre" || name == "circumcenter") {
      if (sc.points.size() != 3) t.fail("'circumcentre' needs exactly three points");
      return sc.cylinder().center;
    }
    t.fail("expected 'centroid', 'circumcentre' or a point [x, y, z], found '" + name + "'");
  }
  return t.as_vec3();
}

Pose parse_pose_section(const YamlSection& p, const Scenario& sc, const std::string& role,
                        const std::vector<std::string>& extra_keys) {
  std::vector<std::string> keys = {"centre", "look_at", "roll_deg", "quaternion"};
  keys.insert(keys.end(), extra_keys.begin(), extra_keys.end());
  p.allow_only(keys);
  const Vec3 c = p.vec3("centre");
  Pose pose;
  if (p.has("quaternion")) {
    if (p.has("look_at") || p.has("roll_deg")) p.fail("quaternion", "give either 'quaternion' or 'look_at'/'roll_deg', not both");
    const auto q = p.numbers("quaternion");
    if (q.size() != 4) p.fail("quaternion", "expected [qw, qx, qy, qz]");
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(std::abs(n - 1) <= 1e-6)) p.fail("quaternion", "expected a unit quaternion, norm is " + std::to_string(n));
    pose = Pose::from_quaternion(c, q[0], q[1], q[2], q[3]);
  } else {
    const Vec3 target = parse_look_target(p, "look_at", sc);
    if ((target - c).norm() < 1e-12) p.fail("look_at", "the look-at target coincides with the camera centre");
    pose = look_at(c, target, p.number("roll_deg", 0.0) * kDeg);
  }
  if (!role.empty()) {
    for (std::size_t i = 0; i < sc.points.size(); ++i) {
      const double z = pose.to_camera(sc.points[i]).z();
      if (!(z > sc.z_min))
        p.fail("the " + role + " pose has point " + std::to_string(i + 1) + " behind the camera (Z = " + format_number(z) + ")");
    }
  }
  return pose;
}

const std::vector<std::string>& scenario_top_level_keys() {
  static const std::vector<std::string> keys = {"name",  "description", "points",      "points_file",
                                                "noise", "camera",      "eval",        "sweep",
                                                "reconstruct", "servo", "validate", "temporal", "run"};
  return keys;
}

Vec3 Scenario::centroid() const {
  Vec3 c = Vec3::Zero();
  for (const auto& p : points) c += p;
  return c / static_cast<double>(points.size());
}

void validate_points(const Points3& points, const std::string& file, int line, const std::string& where) {
  if (points.empty()) throw InputError(file, line, where, "no object points");
  // One or two points give L (2 or 4 rows) a rank <= 4 < 6 at every pose: every map and evaluation would be
  // singular everywhere, and there is no cylinder. Refused here, for every command and the Python package.
  if (points.size() < 3)
    throw InputError(file, line, where, std::to_string(points.size()) + " object point" + (points.size() == 1 ? "" : "s") +
                                            ", expected at least 3 (with n points L has 2n rows: rank <= " +
                                            std::to_string(2 * points.size()) + " < 6 at every pose)");
  if (points.size() > kMaxScenePoints)
    throw InputError(file, line, where, std::to_string(points.size()) + " object points, expected at most " +
                                            std::to_string(kMaxScenePoints) + " (L has two rows per point)");
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (!(std::abs(points[i][k]) <= kMaxCoordinate)) {
        std::ostringstream msg;
        msg.precision(17);
        msg << "point " << i + 1 << " has coordinate " << "XYZ"[k] << " = " << points[i][k]
            << ", out of the supported scale: expected |value| <= 1e12 (rescale the scene)";
        throw InputError(file, line, where, msg.str());
      }
  if (points.size() >= 2) {
    double extent = 0;  // the largest distance from the first point: within a factor 2 of the diameter
    for (const auto& p : points) extent = std::max(extent, (p - points[0]).norm());
    if (!(extent >= kMinSceneExtent)) {
      std::ostringstream msg;
      msg.precision(6);
      msg << "the object points span " << extent << ", out of the supported scale: expected an extent >= "
          << kMinSceneExtent << " (rescale the scene)";
      throw InputError(file, line, where, msg.str());
    }
  }
  if (points.size() == 3) {
    try {
      triangle_geometry(points[0], points[1], points[2]);
    } catch (const GeometryError& e) {
      throw InputError(file, line, where, e.what());
    }
  } else if (points.size() > 3) {
    double scale = 0;
    for (const auto& p : points) scale = std::max(scale, (p - points[0]).norm());
    double best = 0;
    for (std::size_t i = 1; i < points.size(); ++i)
      for (std::size_t j = i + 1; j < points.size(); ++j)
        best = std::max(best, (points[i] - points[0]).cross(points[j] - points[0]).norm());
    if (!(best > 1e-9 * scale * scale))
      throw InputError(file, line, where, "all object points are collinear: L is singular at every pose");
  }
}

Scenario parse_scenario_section(const YamlSection& root) {
  Scenario sc;
  sc.file = root.file();
  sc.root = root;
  if (!root.is_map()) root.fail("a scenario is a YAML mapping (name:, points:, ...)");
  root.allow_only(scenario_top_level_keys());
  sc.name = root.string("name", sc.file.empty() ? "scenario" : sc.file.stem().string());
  // The name becomes the output directory's name: an empty one would write straight into its parent.
  if (sc.name.empty() || sc.name == "." || sc.name == "..")
    root.fail("name", "expected a non-empty name of letters, digits, '_', '-' or '.', found '" + sc.name + "'");
  for (char ch : sc.name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.'))
      root.fail("name", "expected letters, digits, '_', '-' or '.', found '" + sc.name + "'");
  sc.description = root.string("description", "");
  if (root.has("points") == root.has("points_file")) root.fail("give exactly one of 'points' or 'points_file'");
  int pts_line = root.line();
  if (root.has("points")) {
    const YamlSection ps = root.child("points");
    pts_line = ps.line();
    for (const auto& p : ps.items()) sc.points.push_back(p.as_vec3());
    validate_points(sc.points, root.file(), pts_line, "points");
  } else {
    std::filesystem::path pf = root.string("points_file");
    if (pf.is_relative() && !sc.file.empty()) pf = sc.file.parent_path() / pf;
    sc.points = read_points_csv(pf);
    validate_points(sc.points, pf.string(), 0, "points");
  }
  if (auto cam = root.optional_child("camera")) {
    cam->allow_only({"fx", "fy", "u0", "v0", "width", "height"});
    Intrinsics k;
    k.fx = cam->positive("fx", k.fx);
    k.fy = cam->positive("fy", k.fy);
    k.u0 = cam->number("u0", k.u0);
    k.v0 = cam->number("v0", k.v0);
    k.width = static_cast<int>(cam->integer("width", k.width));
    k.height = static_cast<int>(cam->integer("height", k.height));
    if (k.width <= 0 || k.height <= 0) cam->fail("width and height must be > 0");
    sc.camera = k;
  }
  if (auto nz = root.optional_child("noise")) parse_noise(*nz, sc);
  else sc.noise = NoiseModel::uniform(static_cast<int>(sc.points.size()), 1.0);
  if (auto ev = root.optional_child("eval")) parse_eval(*ev, sc);
  return sc;
}

Scenario load_scenario(const std::filesystem::path& file) {
  return parse_scenario_section(YamlSection::load_file(file));
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name) {
  return parse_scenario_section(YamlSection::parse(yaml_text, source_name));
}

Scenario scenario_from_points(const Points3& points, const std::string& name, double sigma) {
  validate_points(points, "", 0, "points");
  Scenario sc;
  sc.name = name;
  sc.points = points;
  sc.noise = NoiseModel::uniform(static_cast<int>(points.size()), sigma);
  YAML::Node root(YAML::NodeType::Map);
  root["name"] = name;
  for (const auto& p : points) {
    YAML::Node v(YAML::NodeType::Sequence);
    v.SetStyle(YAML::EmitterStyle::Flow);
    for (int k = 0; k < 3; ++k) v.push_back(p[k]);
    root["points"].push_back(v);
  }
  sc.root = YamlSection(root, "", "");
  return sc;
}

std::string Scenario::resolved_yaml() const {
  YAML::Node out = YAML::Clone(root.node());
  if (!out.IsMap()) out = YAML::Node(YAML::NodeType::Map);
  out["name"] = name;
  out.remove("points_file");
  YAML::Node pts(YAML::NodeType::Sequence);
  for (const auto& p : points) {
    YAML::Node v(YAML::NodeType::Sequence);
    v.SetStyle(YAML::EmitterStyle::Flow);
    for (int k = 0; k < 3; ++k) v.push_back(p[k]);
    pts.push_back(v);
  }
  out["points"] = pts;
  YAML::Node nz(YAML::NodeType::Map);
  YAML::Node sx(YAML::NodeType::Sequence), sy(YAML::NodeType::Sequence);
  sx.SetStyle(YAML::EmitterStyle::Flow);
  sy.SetStyle(YAML::EmitterStyle::Flow);
  for (int i = 0; i < noise.size(); ++i) {
    sx.push_back(noise.sigma_x[i]);
    sy.push_back(noise.sigma_y[i]);
  }
  nz["sigma_x"] = sx;
  nz["sigma_y"] = sy;
  out["noise"] = nz;
  YAML::Node ev(YAML::NodeType::Map);
  ev["rank_rtol"] = rank_rtol;
  ev["z_min"] = z_min;
  YAML::Node poses(YAML::NodeType::Sequence);
  for (const auto& p : eval_poses) {
    YAML::Node e(YAML::NodeType::Map);
    e["name"] = p.name;
    YAML::Node c(YAML::NodeType::Sequence), q(YAML::NodeType::Sequence);
    c.SetStyle(YAML::EmitterStyle::Flow);
    q.SetStyle(YAML::EmitterStyle::Flow);
    for (int k = 0; k < 3; ++k) c.push_back(p.w_T_c.w_c[k]);
    const auto qq = p.w_T_c.quaternion();
    q.push_back(qq.w());
    q.push_back(qq.x());
    q.push_back(qq.y());
    q.push_back(qq.z());
    e["centre"] = c;
    e["quaternion"] = q;
    poses.push_back(e);
  }
  ev["poses"] = poses;
  out["eval"] = ev;
  YAML::Emitter em;
  em.SetDoublePrecision(17);
  em << out;
  return std::string(em.c_str()) + "\n";
}

EvalContext make_eval_context(const Scenario& sc) {
  EvalContext ctx;
  ctx.points = sc.points;
  ctx.s = sc.noise.information_diagonal();
  // The singular set the distance columns measure to: the cylinder, or (n >= 4) the exact centres; points
  // the exact solver refuses (a collinear triple, repeated points) have none here — the evaluations flag them.
  try {
    if (sc.points.size() >= 3) ctx.singular = singular::singular_locus(sc.points);
  } catch (const GeometryError&) {
    ctx.singular = SingularLocus::none();
  }
  ctx.rank_rtol = sc.rank_rtol;
  ctx.z_min = sc.z_min;
  return ctx;
}

std::filesystem::path data_dir() {
  if (const char* d = std::getenv("VSING_DATA_DIR")) return d;
#ifdef VSING_INSTALL_DATA_REL
  // An installed vsing (bin/vsing beside share/vsing/data) uses its own copy, whatever the working directory;
  // a build tree's program has no such directory beside it and falls through to the source tree.
  if (auto d = installed_dir(VSING_INSTALL_DATA_REL); !d.empty()) return d;
#endif
  return VSING_SOURCE_DATA_DIR;
}

std::filesystem::path default_scenario_path() { return data_dir() / "scenarios" / "default.yaml"; }

std::vector<BundledScenario> bundled_scenarios(const std::filesystem::path& data) {
  std::vector<BundledScenario> out;
  const std::filesystem::path dir = data / "scenarios";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return out;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.path().extension() != ".yaml" || !e.is_regular_file(ec)) continue;
    BundledScenario b;
    b.name = e.path().stem().string();
    b.file = e.path();
    try {
      b.description = YamlSection::load_file(e.path()).string("description", "");
    } catch (const Error& err) {
      b.description = std::string("(does not parse: ") + err.what() + ")";
    }
    out.push_back(std::move(b));
  }
  std::sort(out.begin(), out.end(), [](const BundledScenario& a, const BundledScenario& b) { return a.name < b.name; });
  return out;
}

std::filesystem::path resolve_scenario(const std::string& arg, const std::string& where, const std::filesystem::path& data) {
  const std::filesystem::path given(arg);
  std::error_code ec;
  if (std::filesystem::exists(given, ec)) return given;
  const bool bare = !arg.empty() && arg.find('/') == std::string::npos && arg.find('\\') == std::string::npos &&
                    given.extension() != ".yaml" && given.extension() != ".yml" && arg != "." && arg != "..";
  if (!bare) return given;
  const std::filesystem::path bundled = data / "scenarios" / (arg + ".yaml");
  if (std::filesystem::is_regular_file(bundled, ec)) return bundled;
  std::string names;
  for (const auto& b : bundled_scenarios(data)) names += (names.empty() ? "" : ", ") + b.name;
  throw InputError("command line", 0, where,
                   "no file '" + arg + "' and no bundled scenario of that name in " + (data / "scenarios").string() +
                       ", expected a scenario file or one of: " + (names.empty() ? std::string("(none found)") : names) +
                       " (`vsing scenarios` lists them)");
}

}  // namespace vsing
