// Argument checks, pose layouts, dict → YAML and JSON → Python for the compiled module.
#include "common.h"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

#include "vsing/core/cancel.h"
#include "vsing/core/format_number.h"
#include "vsing/io/input_error.h"
#include "vsing/io/memory_budget.h"
#include "vsing/runtime/thread_count.h"

namespace vsing::py {

namespace {
std::string shape_str(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string num(double v) { return format_number(v); }
}  // namespace

Array as_array(const py::handle& obj, const std::string& name) {
  py::array raw = py::array::ensure(obj);
  if (!raw) throw ArgumentError(name + ": expected an array of numbers, got " + std::string(py::str(py::type::of(obj).attr("__name__"))));
  const char kind = raw.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw ArgumentError(name + ": expected an array of real numbers (float or int dtype), got dtype " +
                        std::string(py::str(raw.dtype())));
  // The float64 C-contiguous copy (when needed) may not fit: Array(raw) raises numpy's MemoryError, where
  // Array::ensure would clear it and return a null array (a segfault at its first use).
  if (!(raw.flags() & py::array::c_style) || kind != 'f' || raw.itemsize() != 8) {
    check_call_memory(name, static_cast<double>(raw.size()) * 8.0,
                      "a float64 copy of " + std::to_string(raw.size()) + " numbers (the array is not C-contiguous float64)");
  }
  return Array(raw);
}

void check_call_memory(const std::string& name, double bytes, const std::string& what) {
  try {
    check_memory("arguments", name, bytes, what, "fewer poses per call (split the array into batches)");
  } catch (const InputError& e) {
    if (e.field() != name) throw;  // a malformed $VSING_MEMORY_LIMIT, named as such
    throw ArgumentError(name + ": " + e.message());
  }
}

void interruptible(const std::function<void()>& work, bool small) {
  if (small) {
    py::gil_scoped_release nogil;
    work();
    return;
  }
  CancelToken token;
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::exception_ptr error;
  std::thread worker;
  {
    py::gil_scoped_release nogil;
    try {
      worker = std::thread([&] {
        {
          CancelScope scope(&token);
          try {
            work();
          } catch (...) {
            error = std::current_exception();
          }
        }
        std::lock_guard<std::mutex> lock(m);
        done = true;
        cv.notify_one();
      });
    } catch (const std::system_error&) {  // no thread to be had: run it here, uninterruptible
      work();
      return;
    }
  }
  bool interrupted = false;
  for (;;) {
    {
      py::gil_scoped_release nogil;
      std::unique_lock<std::mutex> lock(m);
      if (cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) break;
    }
    // With the GIL, on the calling thread: Python runs its signal handlers here (only the main thread's calls
    // do, so a call from another thread is not interrupted). After the first, the work is only waited for.
    if (!interrupted && PyErr_CheckSignals() != 0) {
      interrupted = true;
      token.request();
    }
  }
  {
    py::gil_scoped_release nogil;
    worker.join();
  }
  if (interrupted) throw py::error_already_set();  // the handler's exception (KeyboardInterrupt), now set
  if (error) std::rethrow_exception(error);
}

void require_finite(const Array& a, const std::string& name) {
  const double* d = a.data();
  const py::ssize_t n = a.size();
  const py::ssize_t row = a.ndim() > 1 ? a.size() / std::max<py::ssize_t>(a.shape(0), 1) : 1;
  for (py::ssize_t i = 0; i < n; ++i)
    if (!std::isfinite(d[i])) {
      const std::string where = a.ndim() > 1 ? name + "[" + std::to_string(i / row) + "]" : name;
      throw ArgumentError(where + ": expected finite numbers, found " + num(d[i]));
    }
}

Points3 points_arg(const py::handle& obj, const std::string& name) {
  const Array a = as_array(obj, name);
  if (a.ndim() != 2 || a.shape(1) != 3 || a.shape(0) < 3)
    throw ArgumentError(name + ": expected an array of shape (n, 3) with n >= 3, got " + shape_str(a));
  require_finite(a, name);
  Points3 p(static_cast<std::size_t>(a.shape(0)));
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = Vec3(a.at(i, 0), a.at(i, 1), a.at(i, 2));
  try {
    validate_points(p, "", 0, name);
  } catch (const InputError& e) {
    throw ArgumentError(name + ": " + e.message());
  }
  return p;
}

PoseArray poses_arg(const py::handle& obj, const std::string& name, bool check_finite) {
  PoseArray p;
  p.a = as_array(obj, name);
  const auto& a = p.a;
  if (a.ndim() == 1 && a.shape(0) == 7) {
    p.single = true, p.size = 1;
  } else if (a.ndim() == 2 && a.shape(0) == 4 && a.shape(1) == 4) {
    p.single = true, p.matrix = true, p.size = 1;
  } else if (a.ndim() == 2 && a.shape(1) == 7) {
    p.size = static_cast<std::size_t>(a.shape(0));
  } else if (a.ndim() == 3 && a.shape(1) == 4 && a.shape(2) == 4) {
    p.matrix = true, p.size = static_cast<std::size_t>(a.shape(0));
  } else {
    throw ArgumentError(name + ": expected poses of shape (N, 7) [cx, cy, cz, qw, qx, qy, qz] or (N, 4, 4) w_T_c, got " +
                        shape_str(a));
  }
  if (!check_finite) return p;
  const double* d = a.data();
  const std::size_t row = p.matrix ? 16 : 7;
  for (std::size_t i = 0; i < p.size * row; ++i)
    if (!std::isfinite(d[i])) throw ArgumentError(p.where(i / row, name) + ": expected finite numbers, found " + num(d[i]));
  return p;
}

std::string PoseArray::where(std::size_t k, const std::string& name) const {
  return single ? name : name + "[" + std::to_string(k) + "]";
}

Pose PoseArray::checked_at(std::size_t k, const std::string& name) const {
  const std::size_t row = matrix ? 16 : 7;
  const double* d = a.data() + row * k;
  for (std::size_t i = 0; i < row; ++i)
    if (!std::isfinite(d[i])) throw ArgumentError(where(k, name) + ": expected finite numbers, found " + num(d[i]));
  return at(k, name);
}

Pose PoseArray::at(std::size_t k, const std::string& name) const {
  if (!matrix) {
    const double* r = a.data() + 7 * k;
    try {
      return Pose::from_quaternion(Vec3(r[0], r[1], r[2]), r[3], r[4], r[5], r[6]);
    } catch (const Error& e) {
      throw ArgumentError(where(k, name) + ": " + e.what() + " (columns cx, cy, cz, qw, qx, qy, qz)");
    }
  }
  const double* m = a.data() + 16 * k;
  Mat3 R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = m[4 * i + j];
  if (m[12] != 0 || m[13] != 0 || m[14] != 0 || m[15] != 1)
    throw ArgumentError(where(k, name) + ": expected a homogeneous matrix w_T_c with last row [0, 0, 0, 1]");
  const double err = (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (!(err <= 1e-6) || !(R.determinant() > 0))
    throw ArgumentError(where(k, name) + ": the rotation block is not a rotation (max |RᵀR − I| = " + num(err) + ", det = " +
                        num(R.determinant()) + "), expected orthonormal within 1e-6 with det +1");
  return Pose(R, Vec3(m[3], m[7], m[11]));
}

Pose pose_arg(const py::handle& obj, const std::string& name) {
  const PoseArray p = poses_arg(obj, name);
  if (!p.single) throw ArgumentError(name + ": expected one pose, shape (7,) or (4, 4)");
  return p.at(0, name);
}

void pose_row(const Pose& p, double* o) {
  const Eigen::Quaterniond q = p.quaternion();
  o[0] = p.w_c.x(), o[1] = p.w_c.y(), o[2] = p.w_c.z(), o[3] = q.w(), o[4] = q.x(), o[5] = q.y(), o[6] = q.z();
}

namespace {
// The path of the value being converted, as a vector (formatted only for an error message).
std::string path_str(const std::vector<std::string>& path, const std::string& where) {
  std::string s = where;
  for (const auto& p : path) s += (p[0] == '[' || s.empty()) ? p : "." + p;
  return s.empty() ? "value" : s;
}

YAML::Node to_yaml_at(const py::handle& obj, std::vector<std::string>& path, const std::string& where) {
  if (path.size() > static_cast<std::size_t>(kMaxYamlDepth)) {
    path.resize(4);  // enough to find it; a dict that contains itself would give an endless name
    throw ArgumentError(path_str(path, where) + "...: nested deeper than " + std::to_string(kMaxYamlDepth) +
                        " levels, expected a YAML-like tree (does a dict or list contain itself?)");
  }
  if (obj.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(obj)) return YAML::Node(obj.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(obj)) return YAML::Node(std::string(py::str(obj)));
  if (py::isinstance<py::float_>(obj)) return YAML::Node(num(obj.cast<double>()));
  if (py::isinstance<py::str>(obj)) return YAML::Node(obj.cast<std::string>());
  if (py::isinstance<py::dict>(obj)) {
    YAML::Node n(YAML::NodeType::Map);
    for (const auto& kv : obj.cast<py::dict>()) {
      const std::string key = py::str(kv.first);
      path.push_back(key.empty() ? "''" : key);
      n[key] = to_yaml_at(kv.second, path, where);
      path.pop_back();
    }
    return n;
  }
  if (py::isinstance<py::array>(obj)) return to_yaml_at(obj.attr("tolist")(), path, where);
  if (py::hasattr(obj, "item") && py::hasattr(obj, "dtype")) return to_yaml_at(obj.attr("item")(), path, where);  // numpy scalar
  if (py::isinstance<py::list>(obj) || py::isinstance<py::tuple>(obj)) {
    YAML::Node n(YAML::NodeType::Sequence);
    std::size_t i = 0;
    for (const auto& v : obj) {
      path.push_back("[" + std::to_string(i++) + "]");
      n.push_back(to_yaml_at(v, path, where));
      path.pop_back();
    }
    return n;
  }
  throw ArgumentError(path_str(path, where) + ": cannot express a " + std::string(py::str(py::type::of(obj).attr("__name__"))) +
                      " in YAML, expected dict, list, str, number, bool or None");
}
}  // namespace

YAML::Node to_yaml(const py::handle& obj, const std::string& where) {
  std::vector<std::string> path;
  return to_yaml_at(obj, path, where);
}

YamlSection section_from_dict(const py::handle& obj, const std::string& name) {
  if (!py::isinstance<py::dict>(obj)) throw ArgumentError(name + ": expected a dict (the YAML mapping of the section)");
  return YamlSection(to_yaml(obj, name), "", name);
}

py::object from_json(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& v : j) l.append(from_json(v));
      return std::move(l);
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = from_json(it.value());
      return std::move(d);
    }
    default: return py::none();
  }
}

namespace {
std::string type_and_repr(const py::handle& obj) {
  std::string r = py::repr(obj);
  if (r.size() > 60) r = r.substr(0, 57) + "...";
  return std::string(py::str(py::type::of(obj).attr("__name__"))) + " " + r;
}
}  // namespace

double real_arg(const py::handle& obj, const std::string& name) {
  if (!obj || py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj) || obj.is_none() || !PyNumber_Check(obj.ptr()))
    throw py::type_error(name + ": expected a number, got " + (obj ? type_and_repr(obj) : std::string("nothing")));
  const double v = PyFloat_AsDouble(obj.ptr());
  if (v == -1.0 && PyErr_Occurred()) {
    const bool overflow = PyErr_ExceptionMatches(PyExc_OverflowError);
    PyErr_Clear();
    if (overflow) throw ArgumentError(name + ": expected a number within the range of a double, got " + type_and_repr(obj));
    throw py::type_error(name + ": expected a number, got " + type_and_repr(obj));
  }
  return v;
}

double positive_arg(const py::handle& obj, const std::string& name, const std::string& what) {
  const double v = real_arg(obj, name);
  if (!(v > 0) || !std::isfinite(v)) throw ArgumentError(name + ": expected a finite number > 0" + what + ", got " + num(v));
  return v;
}

namespace {
// obj as a Python int (int, numpy integer, bool; a float, str or None is a TypeError naming the argument).
py::object index_of(const py::handle& obj, const std::string& name) {
  if (!obj || py::isinstance<py::float_>(obj) || obj.is_none() || py::isinstance<py::str>(obj))
    throw py::type_error(name + ": expected an integer, got " + (obj ? type_and_repr(obj) : std::string("nothing")));
  py::object i = py::reinterpret_steal<py::object>(PyNumber_Index(obj.ptr()));
  if (!i) {
    PyErr_Clear();
    throw py::type_error(name + ": expected an integer, got " + type_and_repr(obj));
  }
  return i;
}
}  // namespace

long long int_arg(const py::handle& obj, const std::string& name, long long lo, long long hi) {
  const py::object i = index_of(obj, name);
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
  if (overflow || v < lo || v > hi)
    throw ArgumentError(name + ": expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                        std::string(py::str(i)));
  return v;
}

std::string str_arg(const py::handle& obj, const std::string& name) {
  if (!obj || !py::isinstance<py::str>(obj))
    throw py::type_error(name + ": expected a string, got " + (obj ? type_and_repr(obj) : std::string("nothing")));
  return obj.cast<std::string>();
}

bool bool_arg(const py::handle& obj, const std::string& name) {
  if (obj && (obj.ptr() == Py_True || obj.ptr() == Py_False)) return obj.ptr() == Py_True;
  if (obj && std::string(Py_TYPE(obj.ptr())->tp_name) == "numpy.bool_") return obj.cast<bool>();
  throw py::type_error(name + ": expected a bool (True or False), got " + (obj ? type_and_repr(obj) : std::string("nothing")));
}

int threads_arg(const py::handle& obj) {
  const py::object i = index_of(obj, "threads");
  int overflow = 0;
  const long long t = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
  if (overflow < 0 || (!overflow && t < 0))
    throw ArgumentError("threads: expected 0 (all cores) or a positive number, got " + std::string(py::str(i)));
  return overflow > 0 ? hardware_threads() : clamp_threads(static_cast<long>(std::min<long long>(t, std::numeric_limits<long>::max())));
}

}  // namespace vsing::py
