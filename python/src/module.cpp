// The compiled module vsing._vsing: one function per capability; errors become Python exceptions
// (vsing::InputError → vsing.InputError with .field/.line/.file, bad arguments and geometry → ValueError).
#include "common.h"
#include "vsing/io/input_error.h"

namespace vsing::py {
namespace {

void translate(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const InputError& e) {
    py::object cls = py::module_::import("vsing._errors").attr("InputError");
    py::object line = e.line() > 0 ? py::object(py::int_(e.line())) : py::object(py::none());
    py::object file = e.file().empty() ? py::object(py::none()) : py::object(py::str(e.file()));
    py::object field = e.field().empty() ? py::object(py::none()) : py::object(py::str(e.field()));
    py::object inst = cls(py::str(e.what()), py::arg("message") = e.message(), py::arg("field") = field,
                          py::arg("line") = line, py::arg("file") = file);
    PyErr_SetObject(cls.ptr(), inst.ptr());
  } catch (const ArgumentError& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  } catch (const GeometryError& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  } catch (const Error& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  }
}

}  // namespace
}  // namespace vsing::py

PYBIND11_MODULE(_vsing, m) {
  namespace vp = vsing::py;
  m.doc() = "vsing's compiled core: singularity maps, FIM metrics, cylinder reconstruction, servo, validation, temporal analysis";
  pybind11::register_exception_translator(&vp::translate);
  vp::bind_core(m);
  vp::bind_scenario(m);
  vp::bind_map(m);
  vp::bind_reconstruct(m);
  vp::bind_singular_set(m);
  vp::bind_servo(m);
  vp::bind_validate(m);
  vp::bind_temporal(m);
}
