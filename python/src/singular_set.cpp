// Binding of vsing/singular/singular_set: every real singular camera centre of n points, exact and
// certified, as the JSON `vsing singular-set` writes (singular_set.json).
#include "common.h"
#include "vsing/singular/singular_set_json.h"
#include "vsing/singular/singular_set.h"

namespace vsing::py {
namespace {

py::object singular_set(const py::object& points, double near_tau) {
  const Points3 pts = points_arg(points);
  if (pts.size() < 3) throw ArgumentError("points: need at least three points, got " + std::to_string(pts.size()));
  if (!(near_tau >= 0 && near_tau < 1)) throw ArgumentError("near_tau: expected a number in [0, 1), found " + std::to_string(near_tau));
  nlohmann::json j;
  {
    py::gil_scoped_release nogil;
    j = singular::to_json(singular::singular_set(pts));
    if (pts.size() >= 4 && near_tau > 0) {
      singular::NearSingularOptions o;
      o.tau = near_tau;
      j["near"] = singular::to_json(singular::near_singular_set(pts, o));
    }
  }
  return from_json(j);
}

}  // namespace

void bind_singular_set(py::module_& m) { m.def("singular_set", &singular_set, py::arg("points"), py::arg("near_tau") = 1e-5); }

}  // namespace vsing::py
