// Parsing the validate section and drawing the start poses.
#include "vsing/validate/campaign.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "vsing/config/schema_json.h"
#include "vsing/config/schema_yaml.h"
#include "vsing/core/format_number.h"
#include "vsing/servo/config.h"
#include "vsing/servo/output_json.h"
#include "vsing/config/scenario.h"
#include "vsing/singular/singular_set.h"

namespace vsing::validate {

std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double uniform01(std::uint64_t seed, std::uint64_t index, std::uint64_t stream, std::uint64_t k) {
  const std::uint64_t h = mix64(mix64(mix64(mix64(seed) ^ index) ^ stream) ^ k);
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

double gaussian(std::uint64_t seed, std::uint64_t index, std::uint64_t stream, std::uint64_t k) {
  const double u1 = 1.0 - uniform01(seed, index, stream, 2 * k);  // (0, 1]
  const double u2 = uniform01(seed, index, stream, 2 * k + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * M_PI * u2);
}

namespace {
constexpr double kDeg = M_PI / 180.0;

std::pair<double, double> range(const YamlSection& s, const std::string& key, double scale = 1.0) {
  const auto v = s.numbers(key);
  if (v.size() != 2) s.fail(key, "expected a range [lo, hi]");
  if (!(v[0] <= v[1])) s.fail(key, "expected lo <= hi, found [" + format_number(v[0]) + ", " + format_number(v[1]) + "]");
  return {v[0] * scale, v[1] * scale};
}

void parse_region(const YamlSection& r, const Scenario& sc, Campaign& c) {
  const std::string kind = r.string("kind");
  if (kind == "box") {
    r.allow_only({"kind", "min", "max"});
    c.region.kind = RegionKind::Box;
    c.region.lo = r.vec3("min");
    c.region.hi = r.vec3("max");
    if (!(c.region.lo.array() <= c.region.hi.array()).all()) r.fail("max", "expected max >= min in every coordinate");
  } else if (kind == "shell") {
    r.allow_only({"kind", "distance", "height", "azimuth_deg"});
    c.region.kind = RegionKind::Shell;
    std::tie(c.region.d_lo, c.region.d_hi) = range(r, "distance");
    if (c.singular.kind == SingularLocus::Kind::Points) {
      // Around isolated centres: a distance, no axis to measure a height or an azimuth along.
      for (const char* k : {"height", "azimuth_deg"})
        if (r.has(k)) r.fail(k, std::string("a shell around isolated singular centres (n >= 4) takes no '") + k + "'");
      if (c.region.d_lo < 0) r.fail("distance", "a distance to isolated centres is >= 0, found " + format_number(c.region.d_lo));
      if (c.shell_centres.empty())
        r.fail("kind", "no singular centre is admissible (each lies inside the points' convex hull): no shell to draw around");
      return;
    }
    if (c.region.d_lo < -c.singular.cylinder.radius)
      r.fail("distance", "a signed distance below -radius (" + format_number(-c.singular.cylinder.radius) + ") is not a place");
    std::tie(c.region.h_lo, c.region.h_hi) = range(r, "height");
    if (r.has("azimuth_deg")) {
      std::tie(c.region.az_lo, c.region.az_hi) = range(r, "azimuth_deg", kDeg);
      if (!(c.region.az_hi - c.region.az_lo <= 2 * M_PI * (1 + 1e-12)))
        r.fail("azimuth_deg", "expected a span of at most 360 degrees, found [" + format_number(c.region.az_lo / kDeg) + ", " +
                                  format_number(c.region.az_hi / kDeg) + "]");
    }
  } else if (kind == "list") {
    r.allow_only({"kind", "poses"});
    c.region.kind = RegionKind::List;
    for (const auto& p : r.child("poses").items()) c.region.poses.push_back(parse_pose_section(p, sc, "start"));
    if (c.region.poses.empty()) r.fail("poses", "expected at least one pose");
  } else {
    r.fail("kind", "expected box, shell or list, found '" + kind + "'");
  }
  (void)sc;
}
}  // namespace

Campaign parse_campaign(const Scenario& sc) {
  Campaign c;
  c.file = sc.file.string();
  const auto sec = sc.section("validate");
  if (!sec) return c;
  config::read_yaml(*sec, c);  // the keys the schema reads (Campaign::schema); the custom ones below
  // The singular set: the cylinder (three points) or the exact centres (n >= 4; the servo's limit on n).
  try {
    servo::check_point_count(static_cast<int>(sc.points.size()));
    const singular::SingularSet set = singular::singular_set(sc.points);
    c.singular = set.locus;
    for (const singular::SingularCentre& k : set.centres)
      if (k.admissible) c.shell_centres.push_back(k.position);
  } catch (const Error& e) {
    sec->fail(std::string("the object points: ") + e.what());
  }
  if (c.singular.empty())
    sec->fail("the object points have no real singular centre (" + std::to_string(sc.points.size()) +
              " points): a campaign has nothing to avoid (vsing singular-set shows why)");
  c.sim.singular = c.singular;
  if (c.singular.kind == SingularLocus::Kind::Cylinder) {
    c.distance_scale = c.singular.cylinder.radius;
  } else {
    const Vec3 g = sc.centroid();
    c.distance_scale = 0;
    for (const Vec3& p : sc.points) c.distance_scale = std::max(c.distance_scale, (p - g).norm());
  }
  parse_region(sec->child("region"), sc, c);
  if (c.region.kind == RegionKind::List) {
    if (sec->has("count") && sec->integer("count") != static_cast<long>(c.region.poses.size()))
      sec->fail("count", "a list region has as many starts as poses (" + std::to_string(c.region.poses.size()) + ")");
    c.count = static_cast<long>(c.region.poses.size());
  } else {
    c.count = sec->integer("count");
    if (c.count < 1 || c.count > 100000000) sec->fail("count", "expected an integer in [1, 1e8]");
  }
  c.orientation.target = sc.centroid();
  if (auto o = sec->optional_child("orientation")) {
    o->allow_only({"look_at", "jitter_deg"});
    c.orientation.target = parse_look_target(*o, "look_at", sc);
    c.orientation.jitter_rad = o->positive("jitter_deg", 0.0, true) * kDeg;
  }
  c.sim.points = sc.points;
  c.sim.s = sc.noise.information_diagonal();
  c.sim.camera = sc.camera;
  c.sim.w_T_desired = parse_pose_section(sec->child("desired"), sc, "desired");
  {
    const auto scp = std::make_shared<const Scenario>(sc);
    const Vec3 w_desired = c.sim.w_T_desired.w_c;
    c.make_controller = [scp, w_desired](const YamlSection& s) { return servo::parse_controller(s, *scp, w_desired); };
  }
  if (c.sim.duration / c.sim.dt > 1e7)
    sec->fail("duration", "duration / dt = " + servo::steps_text(c.sim.duration / c.sim.dt) + " steps, expected at most 1e7");

  const auto items = sec->child("controllers").items();
  if (items.empty()) sec->fail("controllers", "expected at least one controller");
  std::set<std::string> names;
  for (const auto& it : items) {
    it.allow_only({"name", "controller", "variants", "grid", "search"});
    const std::string name = it.string("name");
    if (name.empty()) it.fail("name", "expected a non-empty name");
    for (char ch : name)
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-'))
        it.fail("name", "expected letters, digits, '_' or '-', found '" + name + "'");
    const YamlSection ctl = it.child("controller");
    servo::ControllerConfig cfg = servo::parse_controller(ctl, sc, c.sim.w_T_desired.w_c);
    cfg.name = name;
    std::vector<NamedController> add;
    const bool variants = it.boolean("variants", false);
    if (it.has("search")) {
      if (variants || it.has("grid")) it.fail("search", "a search entry has neither grid: nor variants: (one search per entry)");
      if (!names.insert(name).second) it.fail("name", "duplicate controller name '" + name + "'");
      c.searches.push_back(parse_search_spec(it.child("search"), ctl, name));
      continue;
    }
    if (variants && !cfg.active_vision.enabled) it.fail("variants", "variants vary the active-vision task: the controller has none");
    if (variants || it.has("grid")) {
      // variants: true is the grid of every metric x derivative x normalization; cells are parsed from the
      // controller mapping with the cell's values written in, so every value meets the same checks.
      ControllerGrid g;
      g.name = name;
      if (it.has("grid")) g.axes = parse_grid_axes(it.child("grid"), ctl);
      if (variants)
        for (auto& a : variant_axes()) g.axes.push_back(a);
      canonicalize_axes(g.axes, it);
      g.cells = 1;
      for (const auto& a : g.axes) {
        g.cells *= a.size();
        if (g.cells > 10000) it.fail("grid", "more than 10000 cells");
      }
      g.first = static_cast<int>(c.controllers.size());
      g.base = ctl;
      const int gi = static_cast<int>(c.grids.size());
      for (long k = 0; k < g.cells; ++k) {
        const auto idx = g.cell_index(k);
        const std::string cn = cell_name(name, g.axes, idx);
        servo::ControllerConfig cc;
        try {
          cc = servo::parse_controller(cell_controller_section(ctl, g.axes, idx), sc,
                                       c.sim.w_T_desired.w_c);
        } catch (const InputError& e) {
          it.fail(it.has("grid") ? "grid" : "variants", "cell " + cn + ": " + e.field() + ": " + e.message());
        }
        cc.name = cn;
        add.push_back({cn, cc, gi});
      }
      c.grids.push_back(std::move(g));
    } else {
      add.push_back({name, cfg});
    }
    for (auto& a : add) {
      if (!names.insert(a.name).second) it.fail("name", "duplicate controller name '" + a.name + "'");
      c.controllers.push_back(std::move(a));
    }
  }
  if (c.controllers.empty())
    sec->fail("controllers", "expected at least one controller besides the search entries (e.g. the reference without active vision)");
  if (c.controllers.size() > 10000) sec->fail("controllers", "at most 10000 controllers (grid cells included)");
  if (auto f = sec->optional_child("frontier")) {
    if (!is_numeric_grid_key(c.frontier.axis))
      f->fail("axis", "expected a numeric grid key (e.g. active_vision.weight), found '" + c.frontier.axis + "'");
    const std::string search = f->string("search", "grid");
    if (search != "grid" && search != "bisect") f->fail("search", "expected grid or bisect, found '" + search + "'");
    c.frontier.bisect = search == "bisect";
    if (!c.frontier.bisect)
      for (const char* k : {"range", "resolution_decades", "scan"})
        if (f->has(k)) f->fail(k, "only with search: bisect");
    if (c.frontier.bisect) {
      if (f->has("range")) {
        const auto r = f->numbers("range");
        if (r.size() != 2 || !std::isfinite(r[0]) || !std::isfinite(r[1])) f->fail("range", "expected a range [lo, hi] of finite numbers");
        if (!(r[0] > 0 && r[1] > r[0])) f->fail("range", "expected 0 < lo < hi (the axis is probed on a log scale)");
        c.frontier.lo = r[0];
        c.frontier.hi = r[1];
      }
      const long scan = f->integer("scan", 0);
      if (scan != 0 && (scan < 2 || scan > 1000)) f->fail("scan", "expected 0 (one probe per decade) or an integer in [2, 1000]");
      c.frontier.scan = static_cast<int>(scan);
      if (c.grids.empty()) f->fail("search", "search: bisect probes the combinations of a controller with grid: or variants: true; the campaign has none");
      for (const auto& g : c.grids) require_key_section(*f, "axis", c.frontier.axis, *g.base);
    }
  }

  if (auto p = sec->optional_child("pose_check")) {
    auto& pc = c.pose_check;  // its numbers were read with the section (PoseCheckSpec::schema)
    pc.file = p->file();
    pc.samples_line = p->has("samples") ? p->child("samples").line() : p->line();
    if (auto cs = p->optional_child("controllers")) {
      for (const auto& n : cs->items()) {
        const std::string name = n.as_string();
        bool found = false;
        for (const auto& o : c.controllers) found = found || o.name == name;
        if (!found) n.fail("no controller named '" + name + "' in validate.controllers");
        pc.controllers.push_back(name);
      }
    }
  }
  if (c.pose_check.controllers.empty()) c.pose_check.controllers.push_back(c.controllers.front().name);

  // Starts must be usable: draw them once (cheap, up to 1e5) so that a bad region fails here, with its field;
  // beyond that a bad draw fails the run that needs it (GeometryError naming the start).
  for (long i = 0; i < std::min<long>(c.count, 100000); ++i) {
    try {
      (void)start_pose(c, i);
    } catch (const Error& e) {
      sec->fail("region", e.what());
    }
  }
  try {
    c.sim.check();
    for (const auto& nc : c.controllers) nc.config.check();
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    sec->fail(e.what());
  }
  return c;
}

Pose start_pose(const Campaign& c, long i) {
  if (c.region.kind == RegionKind::List) return c.region.poses.at(static_cast<std::size_t>(i));
  const auto idx = static_cast<std::uint64_t>(i);
  // A few attempts (streams 100+a) when a drawn pose has a point behind the camera or sits on the target.
  for (std::uint64_t a = 0; a < 16; ++a) {
    const std::uint64_t st = 100 * (a + 1);
    Vec3 centre;
    if (c.region.kind == RegionKind::Box) {
      for (int k = 0; k < 3; ++k)
        centre[k] = c.region.lo[k] + (c.region.hi[k] - c.region.lo[k]) * uniform01(c.seed, idx, st, k);
    } else if (c.singular.kind == SingularLocus::Kind::Points) {
      // Around admissible centre i mod K: a uniform direction (three normals, normalized) at a uniform distance.
      const Vec3& o = c.shell_centres[static_cast<std::size_t>(i) % c.shell_centres.size()];
      Vec3 u(gaussian(c.seed, idx, st, 0), gaussian(c.seed, idx, st, 1), gaussian(c.seed, idx, st, 2));
      if (!(u.norm() > 1e-12)) continue;
      const double d = c.region.d_lo + (c.region.d_hi - c.region.d_lo) * uniform01(c.seed, idx, st, 3);
      centre = o + d * u.normalized();
    } else {
      const Cylinder& cy = c.singular.cylinder;
      const Vec3 ax = cy.axis.normalized();
      const Vec3 e1 = (std::abs(ax.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(ax).normalized();
      const Vec3 e2 = ax.cross(e1);
      const double d = c.region.d_lo + (c.region.d_hi - c.region.d_lo) * uniform01(c.seed, idx, st, 0);
      const double h = c.region.h_lo + (c.region.h_hi - c.region.h_lo) * uniform01(c.seed, idx, st, 1);
      const double az = c.region.az_lo + (c.region.az_hi - c.region.az_lo) * uniform01(c.seed, idx, st, 2);
      centre = cy.center + (cy.radius + d) * (std::cos(az) * e1 + std::sin(az) * e2) + h * ax;
    }
    if ((c.orientation.target - centre).norm() < 1e-9) continue;
    Pose T = look_at(centre, c.orientation.target);
    if (c.orientation.jitter_rad > 0) {
      Vec6 xi = Vec6::Zero();
      for (int k = 0; k < 3; ++k) xi[3 + k] = c.orientation.jitter_rad * gaussian(c.seed, idx, st + 1, k);
      T = T * se3_exp(xi);
    }
    bool ok = true;
    for (const auto& p : c.sim.points) ok = ok && T.to_camera(p).z() > 1e-9;
    if (ok) return T;
  }
  throw GeometryError("start " + std::to_string(i) +
                      ": no pose with every point in front of the camera in 16 draws (is the region below the points?)");
}

std::string campaign_fingerprint(const Campaign& c) {
  // Everything that makes the runs: the campaign's schema keys (seed, dt, duration, ...), the whole simulation
  // by its schema (noise, classical gain, stop at convergence: a key added there is in the fingerprint without
  // a change here), and the members no schema covers: the points, S (from the scenario's noise.sigma), the
  // camera (field-of-view events and constraints), the starts, the desired pose, the controllers. Not the
  // bootstrap's, the pose check's or the frontier's settings, which read the runs and do not make them.
  nlohmann::json j = config::to_json(c);
  for (const char* reads_the_runs : {"bootstrap", "pose_check", "frontier"}) j.erase(reads_the_runs);
  j["sim"] = config::to_json(c.sim);
  for (const Vec3& p : c.sim.points) j["points"].push_back({p.x(), p.y(), p.z()});
  for (Eigen::Index i = 0; i < c.sim.s.size(); ++i) j["s"].push_back(c.sim.s[i]);
  if (c.sim.camera) {
    const Intrinsics& k = *c.sim.camera;
    j["camera"] = {k.fx, k.fy, k.u0, k.v0, k.width, k.height};
  } else {
    j["camera"] = nullptr;
  }
  j["count"] = c.count;
  j["region"] = {{"kind", c.region.kind == RegionKind::Box ? "box" : c.region.kind == RegionKind::Shell ? "shell" : "list"}};
  for (long i = 0; i < c.count && i < 4096; ++i) {  // the starts themselves (enough to tell regions apart)
    const Pose T = start_pose(c, i);
    const auto q = T.quaternion();
    j["starts"].push_back({T.w_c.x(), T.w_c.y(), T.w_c.z(), q.w(), q.x(), q.y(), q.z()});
  }
  const Pose& D = c.sim.w_T_desired;
  const auto qd = D.quaternion();
  j["desired"] = {D.w_c.x(), D.w_c.y(), D.w_c.z(), qd.w(), qd.x(), qd.y(), qd.z()};
  for (const auto& nc : c.controllers) j["controllers"].push_back({{"name", nc.name}, {"config", servo::controller_json(nc.config)}});
  return j.dump();
}

}  // namespace vsing::validate
