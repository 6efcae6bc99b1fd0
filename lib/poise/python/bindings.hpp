#pragma once
// The pieces of the Python extension poise._core (one function per translation unit that binds a part).
#include <mutex>

#include <pybind11/pybind11.h>

namespace poise::python {

/// Held (with the GIL released) around every call into the library: CGAL's lazy numbers are not thread-safe.
std::mutex& engine_mutex();

void bind_statics(pybind11::module_& m);
void bind_dynamics(pybind11::module_& m);
/// Push recovery (when the sim module is built: POISE_PYTHON_PUSH).
void bind_push(pybind11::module_& m);

}  // namespace poise::python
