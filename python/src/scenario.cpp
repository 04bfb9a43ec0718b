// Bindings of vsing/config/scenario: a scenario from a YAML file or a dict, through the same parser.
#include "common.h"

namespace vsing::py {

void bind_scenario(py::module_& m) {
  py::class_<Scenario, std::shared_ptr<Scenario>>(m, "Scenario", "A validated scenario (see vsing.Scenario).")
      .def_static("load",
                  [](const py::object& path_obj) {
                    const std::string path = str_arg(path_obj, "path");
                    // A NUL would cut the name short: the error would be about another file.
                    if (path.find('\0') != std::string::npos) throw ArgumentError("path: expected a file name without NUL characters");
                    return std::make_shared<Scenario>(load_scenario(path));
                  },
                  py::arg("path"))
      .def_static("from_dict",
                  [](const py::object& d) {
                    if (!py::isinstance<py::dict>(d)) throw ArgumentError("d: expected a dict (the YAML mapping of a scenario)");
                    return std::make_shared<Scenario>(parse_scenario_section(YamlSection(to_yaml(d), "", "")));
                  },
                  py::arg("d"))
      .def_static("from_points",
                  [](const py::object& pts, const py::object& sigma) {
                    const Points3 p = points_arg(pts);
                    return std::make_shared<Scenario>(
                        scenario_from_points(p, "points", positive_arg(sigma, "sigma", " (image noise, normalized units)")));
                  },
                  py::arg("points"), py::arg("sigma") = 1.0)
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly("description", [](const Scenario& s) { return s.description; })
      .def_property_readonly("file", [](const Scenario& s) { return s.file.string(); })
      .def_property_readonly("points",
                             [](const Scenario& s) {
                               py::array_t<double> a({static_cast<py::ssize_t>(s.points.size()), py::ssize_t(3)});
                               for (std::size_t i = 0; i < s.points.size(); ++i)
                                 for (int j = 0; j < 3; ++j) a.mutable_at(i, j) = s.points[i][j];
                               return a;
                             })
      .def_property_readonly("sigma_diagonal",
                             [](const Scenario& s) {
                               const VecX d = s.noise.information_diagonal();
                               py::array_t<double> a(d.size());
                               for (int i = 0; i < d.size(); ++i) a.mutable_at(i) = 1.0 / std::sqrt(d[i]);
                               return a;
                             })
      .def_property_readonly("sections",
                             [](const Scenario& s) {
                               py::list l;
                               for (const auto& kv : s.root.node()) l.append(kv.first.as<std::string>());
                               return l;
                             })
      .def_property_readonly("eval_poses",
                             [](const Scenario& s) {
                               py::array_t<double> a({static_cast<py::ssize_t>(s.eval_poses.size()), py::ssize_t(7)});
                               for (std::size_t k = 0; k < s.eval_poses.size(); ++k) pose_row(s.eval_poses[k].w_T_c, a.mutable_data() + 7 * k);
                               return a;
                             })
      .def_property_readonly("eval_pose_names",
                             [](const Scenario& s) {
                               py::list l;
                               for (const auto& p : s.eval_poses) l.append(p.name);
                               return l;
                             })
      .def("resolved_yaml", &Scenario::resolved_yaml);
  // The bundled scenarios of the package's own data directory (vsing.data_dir(), given by the Python layer:
  // the C++ data_dir() of an imported module knows no install prefix), by the rule of the command line.
  m.def("resolve_scenario",
        [](const std::string& arg, const std::string& data) { return resolve_scenario(arg, "path", data).string(); },
        py::arg("name_or_path"), py::arg("data_dir"));
  m.def("bundled_scenarios",
        [](const std::string& data) {
          py::dict d;
          for (const auto& b : bundled_scenarios(data)) d[py::str(b.name)] = b.description;
          return d;
        },
        py::arg("data_dir"));
}

}  // namespace vsing::py
