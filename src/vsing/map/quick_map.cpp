// The quick map as a one-map `sweep:` section, read by the section's parser, its errors renamed after the
// request's members.
#include "vsing/map/quick_map.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>

#include "vsing/core/format_number.h"
#include "vsing/io/input_error.h"
#include "vsing/config/scenario.h"
#include "vsing/config/yaml_section.h"

namespace vsing::map {

namespace {

constexpr const char* kSliceExpected = "expected x=VALUE, y=VALUE, z=VALUE, vertical, box or cylindrical";

[[noreturn]] void bad(const std::string& member, const std::string& message) { throw InputError("", 0, member, message); }

std::string list_text(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ", ") + format_number(x);
  return "[" + s + "]";
}

// `k` numbers (`what`) in member `member`.
const std::vector<double>& need(const std::vector<double>& v, std::size_t k, const std::string& member, const std::string& what) {
  if (v.size() != k)
    bad(member, "expected " + std::to_string(k) + " numbers (" + what + "), found " +
                    (v.empty() ? std::string("none") : std::to_string(v.size()) + ": " + list_text(v)));
  return v;
}

// A number as the parser reads it back: exact (17 digits), and a non-finite one as "nan" / "inf" / "-inf", which
// it refuses as "expected a finite number" (yaml-cpp's ".nan" would be "expected a number").
YAML::Node number(double v) {
  if (std::isfinite(v)) return YAML::Node(v);
  return YAML::Node(std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
}

YAML::Node sequence(const std::vector<double>& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (double x : v) n.push_back(number(x));
  return n;
}

// "x,y,z" as numbers (the parser checks that there are three, finite); none unless every part is a number.
std::optional<std::vector<double>> numbers_text(const std::string& t) {
  std::vector<double> v;
  const char* p = t.c_str();
  for (;;) {
    char* end = nullptr;
    const double x = std::strtod(p, &end);
    if (end == p) return std::nullopt;
    v.push_back(x);
    p = end;
    while (*p == ' ') ++p;
    if (*p == '\0') return v;
    if (*p++ != ',') return std::nullopt;
  }
}

YAML::Node target(const QuickMapRequest& q) {
  if (!q.look_at) return YAML::Node("centroid");
  if (const auto* point = std::get_if<std::vector<double>>(&*q.look_at)) return sequence(*point);
  const std::string& text = std::get<std::string>(*q.look_at);
  if (const auto v = numbers_text(text)) return sequence(*v);
  return YAML::Node(text);  // a name: the parser knows which
}

// The section's keys that are another member of the request (the others are the member of their own name).
constexpr std::pair<const char*, const char*> kMembers[] = {
    {"type", "slice"}, {"height", "slice"}, {"origin", "slice"}, {"u_axis", "slice"}, {"v_axis", "slice"},
    {"poses_file", "poses"}, {"orientation.quaternion", "fixed"}, {"orientation.count", "cone"},
    {"orientation.half_angle_deg", "cone"}, {"orientation.target", "look_at"}, {"orientation.seed", "seed"},
    {"orientation.roll_deg", "roll_deg"}, {"orientation", "look_at"}};

// The member of an error's field "maps[0].KEY...": KEY itself, an element "KEY[1]", a member "KEY.sub" or a
// part "KEY (u)".
std::string member_of(const std::string& field) {
  const std::string prefix = "maps[0].";
  const std::string key = field.rfind(prefix, 0) == 0 ? field.substr(prefix.size()) : field;
  auto starts = [&](const std::string& k) {
    return key.rfind(k, 0) == 0 && (key.size() == k.size() || std::string("[. ").find(key[k.size()]) != std::string::npos);
  };
  for (const auto& [k, member] : kMembers)
    if (starts(k)) return member;
  return key.substr(0, key.find_first_of("[. "));
}

YAML::Node map_node(const QuickMapRequest& q) {
  YAML::Node m(YAML::NodeType::Map);
  if (q.name) m["name"] = *q.name;
  const bool list = !q.poses.empty();
  if (list && !q.slice.empty()) bad("slice", std::string(kSliceExpected) + ", or a pose file (poses), not both");
  if (list) {
    m["type"] = "list";
    m["poses_file"] = q.poses;
    if (!q.pose_format.empty()) m["pose_format"] = q.pose_format;
  } else if (q.slice == "vertical") {
    m["type"] = "vertical";
    m["azimuth_deg"] = number(q.azimuth_deg);
    m["extent"] = sequence(need(q.extent, 4, "extent", "radial lo, hi, height lo, hi"));
  } else if (q.slice == "box") {
    m["type"] = "box";
    m["extent"] = sequence(need(q.extent, 6, "extent", "x_lo, x_hi, y_lo, y_hi, z_lo, z_hi"));
  } else if (q.slice == "cylindrical") {
    m["type"] = "cylindrical";
    m["r"] = sequence(need(q.r, 2, "r", "lo, hi: radii about the cylinder's axis"));
    m["z"] = sequence(need(q.z, 2, "z", "lo, hi: heights along the axis"));
    if (!q.theta_deg.empty()) m["theta_deg"] = sequence(need(q.theta_deg, 2, "theta_deg", "lo, hi in degrees"));
  } else {
    // "x=C" | "y=C" | "z=H"
    const auto eq = q.slice.find('=');
    const std::string axis = q.slice.substr(0, eq);
    char* end = nullptr;
    const char* value = eq == std::string::npos ? nullptr : q.slice.c_str() + eq + 1;
    const double v = value ? std::strtod(value, &end) : 0;
    if (!value || (axis != "x" && axis != "y" && axis != "z") || end == value || *end != '\0')
      bad("slice", std::string(kSliceExpected) + (q.slice.empty() ? " (or a pose file, poses)" : ", found '" + q.slice + "'"));
    if (axis == "z") {
      m["type"] = "horizontal";
      m["height"] = number(v);
    } else {
      m["type"] = "plane";
      m["origin"] = sequence(axis == "x" ? std::vector<double>{v, 0, 0} : std::vector<double>{0, v, 0});
      m["u_axis"] = sequence(axis == "x" ? std::vector<double>{0, 1, 0} : std::vector<double>{1, 0, 0});
      m["v_axis"] = sequence({0, 0, 1});
    }
    m["extent"] = sequence(need(q.extent, 4, "extent", "u_lo, u_hi, v_lo, v_hi"));
  }
  if (!q.resolution.empty()) m["resolution"] = sequence(q.resolution);
  YAML::Node o(YAML::NodeType::Map);
  if (!q.fixed.empty()) {
    o["policy"] = "fixed";
    o["quaternion"] = sequence(need(q.fixed, 4, "fixed", "qw, qx, qy, qz of w_R_c"));
  } else if (!q.cone.empty()) {
    const auto& c = need(q.cone, 2, "cone", "K, half angle in degrees");
    if (!(c[0] == std::floor(c[0])))
      bad("cone", "expected K, the orientations per centre, a whole number, found " + format_number(c[0]));
    o["policy"] = "cone";
    o["target"] = target(q);
    o["roll_deg"] = number(q.roll_deg);
    o["count"] = number(c[0]);
    o["half_angle_deg"] = number(c[1]);
    o["seed"] = number(q.seed);
  } else if (!list || q.look_at) {  // a pose list keeps its file's orientations unless told where to look
    o["policy"] = "look_at";
    o["target"] = target(q);
    o["roll_deg"] = number(q.roll_deg);
  }
  if (o.size() > 0) m["orientation"] = o;
  if (!q.fields.empty()) {
    YAML::Node f(YAML::NodeType::Sequence);
    for (const auto& name : q.fields) f.push_back(name);
    m["fields"] = f;
  }
  if (q.fov) m["fov"] = true;
  YAML::Node section(YAML::NodeType::Map);
  section["maps"].push_back(m);
  return section;
}

}  // namespace

MapSpec quick_map(const QuickMapRequest& q, const Scenario& sc) {
  try {
    MapSpec spec = parse_sweep_section(YamlSection(map_node(q), "", ""), sc).front();
    if (q.singular_threshold) {
      spec.singular_threshold = *q.singular_threshold;
      spec.check();  // its check, under the member's name
    }
    return spec;
  } catch (const InputError& e) {
    if (!e.file().empty()) throw;  // the pose file's own errors keep their file and line
    throw InputError("", 0, member_of(e.field()), e.message());
  }
}

}  // namespace vsing::map
