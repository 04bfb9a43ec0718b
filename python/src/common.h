// Shared pieces of the compiled module vsing._vsing: array checks that name the argument and the row, the
// pose layouts, the dict → YAML bridge (so a dict goes through the YAML section parsers) and JSON → Python.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <functional>
#include <string>
#include <vector>

#include "vsing/core/pose.h"
#include "vsing/config/scenario.h"

namespace vsing::py {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// Raised as ValueError: a bad argument, named with its row.
struct ArgumentError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// A C-contiguous float64 view of `obj` (a copy only when needed). ValueError unless it holds real numbers.
Array as_array(const py::handle& obj, const std::string& name);
/// The first non-finite entry of a row-major array, as "name[row]" (empty when all are finite).
void require_finite(const Array& a, const std::string& name);

/// Object points (n, 3), n >= 3, finite, validated as the scenario's points are (collinear → ValueError).
Points3 points_arg(const py::handle& obj, const std::string& name = "points");

/// Poses as (N, 7) [cx, cy, cz, qw, qx, qy, qz] or (N, 4, 4) w_T_c, or one pose (7,) / (4, 4) (single = true).
struct PoseArray {
  Array a;
  bool matrix = false;  ///< (…, 4, 4)
  bool single = false;  ///< one pose, no leading N
  std::size_t size = 0;
  /// Pose k; throws ArgumentError "name[k]: …" on a non-unit quaternion or a non-rigid matrix.
  Pose at(std::size_t k, const std::string& name) const;
  /// at(k) after checking that row k is finite (for poses_arg(…, check_finite = false)); needs no GIL.
  Pose checked_at(std::size_t k, const std::string& name) const;
  /// "name[k]" (or "name" for one pose): built only for an error message.
  std::string where(std::size_t k, const std::string& name) const;
};
/// check_finite = false leaves the finiteness of the rows to checked_at (done in parallel by the caller).
PoseArray poses_arg(const py::handle& obj, const std::string& name, bool check_finite = true);
/// One pose (7,) or (4, 4).
Pose pose_arg(const py::handle& obj, const std::string& name);

/// (x, y, z, qw, qx, qy, qz) of a pose (qw >= 0).
void pose_row(const Pose& p, double* out7);

/// A Python value (dict, list, tuple, numpy array, str, number, bool, None) as a YAML node. `where` names it in
/// errors ("controller.visual.weight: cannot express a object in YAML ..."); nesting deeper than kMaxYamlDepth
/// (a dict that contains itself, or junk) is an ArgumentError, not a stack overflow.
YAML::Node to_yaml(const py::handle& obj, const std::string& where = "");
inline constexpr int kMaxYamlDepth = 64;
/// The YamlSection a section parser reads for a dict argument `name` (errors say "<name>.<field>").
YamlSection section_from_dict(const py::handle& obj, const std::string& name);

/// JSON (from the library's summaries and reports) as Python objects (dict, list, float, int, str, None).
py::object from_json(const nlohmann::json& j);

/// Scalar arguments, taken as Python objects so that a wrong type is a TypeError naming the argument
/// ("sigma: expected a number, got str '1'") rather than pybind11's list of signatures.
/// A real number: int, float, numpy scalar (anything with __float__ but str/bytes). A too large int is a ValueError.
double real_arg(const py::handle& obj, const std::string& name);
/// A finite real number > 0: ValueError "name: expected a finite number > 0<what>, got V" otherwise.
double positive_arg(const py::handle& obj, const std::string& name, const std::string& what = "");
/// An integer (int, numpy integer, bool; not float, not str) in [lo, hi]: ValueError outside.
long long int_arg(const py::handle& obj, const std::string& name, long long lo, long long hi);
/// A str (TypeError otherwise; None is not a string).
std::string str_arg(const py::handle& obj, const std::string& name);
/// True or False (or a numpy bool): TypeError otherwise (a str such as "no" would be true).
bool bool_arg(const py::handle& obj, const std::string& name);
/// Worker threads: 0 = all cores, else the number given (ValueError below 0), bounded by the machine's hardware
/// threads (oneTBB cannot make an arena of tens of thousands of threads; the results do not depend on the count).
int threads_arg(const py::handle& threads);

/// Runs `work` (C++ only: it must not touch a Python object) without the GIL, in a thread of its own, while the
/// calling thread checks for signals every 50 ms (PyErr_CheckSignals). When a signal's handler raises (Ctrl-C:
/// KeyboardInterrupt), the work's cancel token (vsing/core/cancel.h) is set, the library's long loops stop at
/// their next poll, and the Python exception propagates once the work has stopped. `small`: the call is short,
/// so it runs on the calling thread (no thread started, nothing to interrupt). C++ exceptions of `work`
/// propagate as they are.
void interruptible(const std::function<void()>& work, bool small = false);
/// Poses below which a per-pose call is run without a thread of its own (tens of microseconds of work).
inline constexpr std::size_t kInterruptibleMinPoses = 4096;

/// Refuses (MemoryError) a call whose arrays would take more than the memory limit of the commands
/// (vsing/io/memory_budget.h; $VSING_MEMORY_LIMIT lowers it) before any of it is allocated: `what` names the
/// request in the message ("poses: 4e8 poses of 3 points ...").
void check_call_memory(const std::string& name, double bytes, const std::string& what);

void bind_core(py::module_& m);
void bind_scenario(py::module_& m);
void bind_map(py::module_& m);
void bind_reconstruct(py::module_& m);
void bind_singular_set(py::module_& m);
void bind_servo(py::module_& m);
void bind_validate(py::module_& m);
void bind_temporal(py::module_& m);

}  // namespace vsing::py
