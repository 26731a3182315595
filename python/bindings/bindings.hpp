#pragma once
// The Python module creepdem._creepdem (pybind11), one file per area; docs/python.md is the reference.

#include <cstdint>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace creepdem::python {

namespace py = pybind11;

/// A numpy view of `values` without a copy, kept alive by `owner` (the Python object that holds the
/// vector). Read-only unless `writeable`: writing would break an invariant the engine keeps.
template <class T>
py::array_t<T> array_view(std::vector<T>& values, py::handle owner, bool writeable) {
    py::array_t<T> a({static_cast<py::ssize_t>(values.size())}, {static_cast<py::ssize_t>(sizeof(T))}, values.data(), owner);
    if (!writeable) a.attr("setflags")(py::arg("write") = false);
    return a;
}

/// A numpy array holding a copy of `values`.
template <class T>
py::array_t<T> array_copy(const std::vector<T>& values) {
    py::array_t<T> a(static_cast<py::ssize_t>(values.size()));
    std::copy(values.begin(), values.end(), a.mutable_data());
    return a;
}

/// Raises KeyboardInterrupt (py::error_already_set) when Ctrl-C arrived; takes the GIL to look.
void check_python_signals();

void bind_errors(py::module_& m);
void bind_scenario(py::module_& m);
void bind_specimen(py::module_& m);
void bind_world(py::module_& m);
void bind_lab_test(py::module_& m);
void bind_analytic(py::module_& m);
void bind_lab_fit(py::module_& m);

}  // namespace creepdem::python
