// Bindings of vsing/map: one map of a `sweep:` section, or the quick map of vsing.sweep(points, slice=...), evaluated
// in memory by the library's sample_map (vsing/map/sweep.h), its columns handed to numpy as they are.
#include <cmath>
#include <limits>

#include "common.h"
#include "schema_py.h"
#include "vsing/io/input_error.h"
#include "vsing/map/map_spec.h"
#include "vsing/map/map_spec_json.h"
#include "vsing/map/quick_map.h"
#include "vsing/map/sweep.h"
#include "vsing/map/sweep_json.h"

namespace vsing::py {
namespace {

// A vector as a numpy array that owns it (no copy).
template <class T>
py::array_t<T> adopt(std::vector<T>&& v, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<T>(std::move(v));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(std::move(shape), owned->data(), owner);
}

py::object number_or_none(double v) { return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none()); }

// <name>.summary.json's numbers (map/sweep_json.h) from the typed summary, without outputs (nothing is written).
py::dict summary_dict(const map::MapSummary& s) {
  py::dict d = to_dict(s);  // the schema's members (map/sweep.h MapSummary::schema); its custom ones below
  if (const auto& m = s.min_sigma_min) {
    py::dict mm;
    mm["value"] = m->value, mm["index"] = m->index;
    mm["position"] = py::list(py::make_tuple(m->position.x(), m->position.y(), m->position.z()));
    d["min_sigma_min"] = mm;
  } else {
    d["min_sigma_min"] = py::none();
  }
  py::dict ranges;
  py::list fields;
  for (std::size_t f = 0; f < s.fields.size(); ++f) {
    fields.append(s.fields[f]);
    if (f < s.ranges.size()) ranges[py::str(s.fields[f])] = py::list(py::make_tuple(number_or_none(s.ranges[f].first), number_or_none(s.ranges[f].second)));
  }
  d["ranges"] = ranges, d["fields"] = fields;
  return d;
}

py::dict run_spec(const map::MapSpec& spec, const Scenario& sc, int threads) {
  const EvalContext ctx = make_eval_context(sc);
  map::MapSamples s;
  try {
    // Always in a worker thread: a small grid can be long (a cone of 10⁵ orientations per sample).
    interruptible([&] { s = map::sample_map(spec, ctx, sc.camera, threads); });
  } catch (const InputError& e) {
    if (!e.file().empty() || e.field() != "resolution") throw;
    throw ArgumentError(e.field() + ": " + e.message());  // beyond memory: a ValueError naming the argument
  }
  const auto n = static_cast<py::ssize_t>(s.summary.samples);
  py::dict fields;
  for (std::size_t f = 0; f < s.fields.size(); ++f) fields[py::str(spec.fields[f])] = adopt(std::move(s.fields[f]), {n});
  py::tuple shape;
  const auto& g = spec.grid;
  switch (g.kind) {
    case map::GridKind::Plane: shape = py::make_tuple(g.b.n, g.a.n); break;
    case map::GridKind::Box:
    case map::GridKind::Cylindrical: shape = py::make_tuple(g.c.n, g.b.n, g.a.n); break;
    case map::GridKind::List: shape = py::make_tuple(static_cast<long>(n)); break;
  }
  // What <name>.summary.json adds to the summary's numbers: the spec's grid and orientation, and the scene.
  const nlohmann::json mj = map::to_json(spec);
  py::dict summary = summary_dict(s.summary);
  summary["grid"] = from_json(mj.at("grid"));
  summary["orientation"] = from_json(mj.at("orientation"));
  summary["scene"] = from_json(map::scene_json(ctx, sc.camera));
  py::dict d;
  d["name"] = spec.name, d["centres"] = adopt(std::move(s.centres), {n, py::ssize_t(3)}), d["fields"] = fields;
  d["summary"] = summary, d["shape"] = shape, d["spec"] = from_json(mj);
  return d;
}

py::dict sweep_section(const std::shared_ptr<Scenario>& sc, const py::object& section, const py::object& name_obj,
                       const py::object& threads_obj) {
  const int threads = threads_arg(threads_obj);
  const std::string name = str_arg(name_obj, "name");
  std::vector<map::MapSpec> maps;
  if (section.is_none()) {
    const auto sw = sc->section("sweep");
    if (!sw) throw InputError(sc->file.string(), 0, "sweep", "the scenario has no 'sweep:' section");
    maps = map::parse_sweep_section(*sw, *sc);
  } else {
    maps = map::parse_sweep_section(section_from_dict(section, "sweep"), *sc);
  }
  if (maps.empty()) throw InputError(sc->file.string(), 0, "sweep.maps", "no maps");
  if (name.empty()) return run_spec(maps.front(), *sc, threads);
  std::string known;
  for (const auto& m : maps) {
    if (m.name == name) return run_spec(m, *sc, threads);
    known += (known.empty() ? "" : ", ") + m.name;
  }
  throw ArgumentError("name: no map named '" + name + "' in the sweep section (maps: " + known + ")");
}

// Numbers of a keyword (a number or a sequence of them), as given: the library checks how many and which.
std::vector<double> numbers_arg(const py::handle& obj, const std::string& name) {
  const Array a = as_array(obj, name);
  return std::vector<double>(a.data(), a.data() + a.size());
}
std::vector<double> optional_numbers(const py::handle& obj, const std::string& name) {
  return obj.is_none() ? std::vector<double>() : numbers_arg(obj, name);
}

// A Python integer (int or numpy integer) as a double: the library checks its range (a too large one is
// refused there, as an out-of-range flag is).
double whole(const py::handle& k) {
  const py::object i = py::reinterpret_steal<py::object>(PyNumber_Index(k.ptr()));
  if (!i) throw py::error_already_set();
  double v = PyLong_AsDouble(i.ptr());
  if (v == -1.0 && PyErr_Occurred()) PyErr_Clear(), v = std::numeric_limits<double>::infinity();
  return v;
}

// vsing.sweep(points, slice=..., ...): the keywords are the members of map::QuickMapRequest; only their
// Python types are checked here (TypeError / ValueError), their values by the library (vsing.InputError with
// the keyword as its field, the message `vsing sweep` prints after the keyword's flag).
py::dict quick_sweep(const std::shared_ptr<Scenario>& sc, const py::object& slice_obj, const py::object& extent_obj,
                     const py::object& resolution_obj, const py::object& fields_obj, const py::object& look_at_obj,
                     const py::object& roll_deg_obj, const py::object& name_obj, const py::object& azimuth_deg_obj,
                     const py::object& r_obj, const py::object& theta_deg_obj, const py::object& z_obj,
                     const py::object& cone_obj, const py::object& seed_obj, const py::object& fixed_obj,
                     const py::object& threads_obj, const py::kwargs& sampling_kwargs) {
  map::QuickMapRequest q;
  q.name = name_obj.is_none() ? std::nullopt : std::optional<std::string>(str_arg(name_obj, "name"));
  q.slice = str_arg(slice_obj, "slice");
  q.extent = numbers_arg(extent_obj, "extent");
  const py::object res = resolution_obj;
  const py::sequence seq = py::isinstance<py::sequence>(res) && !py::isinstance<py::str>(res) ? py::sequence(res) : py::sequence(py::make_tuple(res));
  for (const py::handle k : seq) {
    if (py::isinstance<py::bool_>(k) || !PyIndex_Check(k.ptr()) || py::isinstance<py::float_>(k))
      throw ArgumentError("resolution: expected a whole number N or (N_u, N_v[, N_w]), got " + std::string(py::repr(res)));
    q.resolution.push_back(whole(k));
  }
  if (q.resolution.empty()) throw ArgumentError("resolution: expected a whole number N or (N_u, N_v[, N_w]), got " + std::string(py::repr(res)));
  const py::object look = look_at_obj;
  if (py::isinstance<py::str>(look))
    q.look_at = look.cast<std::string>();
  else
    q.look_at = numbers_arg(look, "look_at");
  q.roll_deg = real_arg(roll_deg_obj, "roll_deg");
  q.azimuth_deg = real_arg(azimuth_deg_obj, "azimuth_deg");
  q.r = optional_numbers(r_obj, "r"), q.theta_deg = optional_numbers(theta_deg_obj, "theta_deg"), q.z = optional_numbers(z_obj, "z");
  q.cone = optional_numbers(cone_obj, "cone");
  if (py::isinstance<py::bool_>(seed_obj) || !PyIndex_Check(seed_obj.ptr()))
    throw py::type_error("seed: expected an integer, got " + std::string(py::str(py::type::of(seed_obj).attr("__name__"))) + " " +
                         std::string(py::repr(seed_obj)));
  q.seed = whole(seed_obj);
  q.fixed = optional_numbers(fixed_obj, "fixed");
  const py::object fields = fields_obj;
  if (py::isinstance<py::str>(fields)) {
    q.fields = {fields.cast<std::string>()};
  } else if (py::isinstance<py::list>(fields) || py::isinstance<py::tuple>(fields)) {
    for (const py::handle f : fields) {
      if (!py::isinstance<py::str>(f)) throw py::type_error("fields: expected a field name or a list of names, got " + std::string(py::repr(fields)));
      q.fields.push_back(f.cast<std::string>());
    }
  } else if (!fields.is_none()) {
    throw py::type_error("fields: expected a field name or a list of names, got " + std::string(py::repr(fields)));
  }
  // The map's sampling keys (MapSampling's schema: singular_threshold, fov) as keywords; quick_map checks them.
  map::MapSampling sampling;
  read_kwargs(sampling_kwargs, sampling, {"chunk_size"}, false);
  q.singular_threshold = sampling.singular_threshold;
  q.fov = sampling.fov;
  const int threads = threads_arg(threads_obj);
  return run_spec(map::quick_map(q, *sc), *sc, threads);
}

py::list map_names(const std::shared_ptr<Scenario>& sc) {
  py::list l;
  const auto sw = sc->section("sweep");
  if (!sw) return l;
  for (const auto& m : map::parse_sweep_section(*sw, *sc)) l.append(m.name);
  return l;
}

}  // namespace

void bind_map(py::module_& m) {
  m.def("sweep", &sweep_section, py::arg("scenario"), py::arg("section") = py::none(), py::arg("name") = "",
        py::arg("threads") = 0, "One map of a sweep section (dict or the scenario's), evaluated in memory.");
  m.def("quick_sweep", &quick_sweep, py::arg("scenario"), py::arg("slice"), py::arg("extent"), py::arg("resolution"),
        py::arg("fields"), py::arg("look_at"), py::arg("roll_deg"), py::arg("name"), py::arg("azimuth_deg"),
        py::arg("r"), py::arg("theta_deg"), py::arg("z"), py::arg("cone"), py::arg("seed"), py::arg("fixed"),
        py::arg("threads"),
        "The quick map of vsing.sweep (keywords: the members of vsing::map::QuickMapRequest, and threads; the sampling "
        "keys of a map as **keywords), in memory.");
  m.def("map_names", &map_names, py::arg("scenario"), "Names of the maps of the scenario's sweep section.");
}

}  // namespace vsing::py
