// The extension poise._core; the public API (docstrings, exact conversions, exceptions) is poise/__init__.py.
#include <string>

#include "bindings.hpp"
#include "poise/core/check.hpp"
#include "poise/core/input_error.hpp"
#include "poise/dyn/model_io.hpp"
#include "poise/gait/walker_spec.hpp"
#include "poise/io/scene_reader.hpp"
#ifdef POISE_PYTHON_PUSH
#include "poise/sim/push_spec.hpp"
#endif

namespace py = pybind11;

namespace {

// Python classes set by poise/__init__.py: InputError(file, path, expected, found) and InvalidArgument
py::object& input_error() {
  static py::object* cls = new py::object();  // never destroyed: lives as long as the interpreter
  return *cls;
}
py::object& invalid_argument() {
  static py::object* cls = new py::object();
  return *cls;
}

void raise_input(const std::string& what, const std::string& file, const std::string& path,
                 const std::string& expected, const std::string& found) {
  if (!input_error()) {
    PyErr_SetString(PyExc_ValueError, what.c_str());
    return;
  }
  py::object e = input_error()(what, file, path, expected, found);
  PyErr_SetObject(input_error().ptr(), e.ptr());
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "poise C++ core (use the package poise, not this module)";
  m.def("_set_error_classes", [](py::object input, py::object invalid) {
    input_error() = std::move(input);
    invalid_argument() = std::move(invalid);
  });
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const poise::InputError& e) {
      // scenes, walker specs, push specs and models share the one input-error type
      raise_input(e.what(), e.file(), e.json_path(), e.expected(), e.found());
    } catch (const poise::InvalidArgument& e) {
      PyErr_SetString(invalid_argument() ? invalid_argument().ptr() : PyExc_ValueError, e.what());
    } catch (const poise::InternalError& e) {
      PyErr_SetString(PyExc_RuntimeError, (std::string("poise internal error (a bug): ") + e.what()).c_str());
    }
  });
  poise::python::bind_statics(m);
  poise::python::bind_dynamics(m);
#ifdef POISE_PYTHON_PUSH
  poise::python::bind_push(m);
  m.attr("has_push") = true;
#else
  m.attr("has_push") = false;
#endif
}
