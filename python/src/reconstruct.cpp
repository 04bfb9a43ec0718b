// Bindings of vsing/reconstruct: the cylinder fits from three points (samples made on the fly) or from a
// map's samples, returned as report.json holds them.
#include <limits>

#include "common.h"
#include "vsing/reconstruct/reconstruct.h"
#include "vsing/reconstruct/reconstruct_json.h"

namespace vsing::py {
namespace {

namespace rec = vsing::reconstruct;

rec::ReconstructOptions options(unsigned seed, const std::string& field) {
  rec::ReconstructOptions o;
  o.seed = seed;
  o.field = field;
  return o;
}

unsigned seed_arg(const py::object& seed) {
  return static_cast<unsigned>(int_arg(seed, "seed", 0, std::numeric_limits<unsigned>::max()));
}

py::object from_points(const py::object& points, const py::object& seed_obj) {
  const Points3 pts = points_arg(points);
  const unsigned seed = seed_arg(seed_obj);
  if (pts.size() != 3) throw ArgumentError("points: the cylinder reconstruction needs exactly three points, got " + std::to_string(pts.size()));
  nlohmann::json j;
  interruptible([&] { j = rec::to_json(rec::reconstruct_from_points(pts, options(seed, ""))); });
  return from_json(j);
}

py::object from_samples(const py::object& centres_obj, const py::object& fields_obj, const py::object& points,
                        const py::object& seed_obj, const py::object& field_obj) {
  const Array c = as_array(centres_obj, "samples.centres");
  if (c.ndim() != 2 || c.shape(1) != 3) throw ArgumentError("samples.centres: expected shape (M, 3)");
  require_finite(c, "samples.centres");
  if (!py::isinstance<py::dict>(fields_obj)) throw ArgumentError("samples.fields: expected a dict of arrays (M,) by name");
  const py::dict fields = fields_obj.cast<py::dict>();
  const unsigned seed = seed_arg(seed_obj);
  const std::string field = str_arg(field_obj, "field");
  PointCloud cloud;
  std::vector<Array> cols;
  for (const auto& kv : fields) {
    const std::string name = py::str(kv.first);
    Array a = as_array(kv.second, "samples.fields['" + name + "']");
    if (a.ndim() != 1 || a.shape(0) != c.shape(0)) throw ArgumentError("samples.fields['" + name + "']: expected shape (M,) like the centres");
    cloud.field_names.push_back(name);
    cols.push_back(a);
  }
  const std::size_t M = static_cast<std::size_t>(c.shape(0)), nf = cols.size();
  cloud.reserve(M);
  std::vector<double> row(nf);
  for (std::size_t i = 0; i < M; ++i) {
    for (std::size_t f = 0; f < nf; ++f) row[f] = cols[f].at(i);
    cloud.add(Vec3(c.at(i, 0), c.at(i, 1), c.at(i, 2)), row.data());
  }
  std::optional<Points3> pts;
  if (!points.is_none()) pts = points_arg(points);
  nlohmann::json j;
  interruptible([&] { j = rec::to_json(rec::reconstruct_from_cloud(cloud, "map", pts, options(seed, field))); });
  return from_json(j);
}

}  // namespace

void bind_reconstruct(py::module_& m) {
  const rec::ReconstructOptions defaults;  // the schema's defaults (options.h), not spelled again here
  m.def("reconstruct_from_points", &from_points, py::arg("points"), py::arg("seed") = defaults.seed);
  m.def("reconstruct_from_samples", &from_samples, py::arg("centres"), py::arg("fields"), py::arg("points") = py::none(),
        py::arg("seed") = defaults.seed, py::arg("field") = defaults.field);
}

}  // namespace vsing::py
