#include <algorithm>
#include <limits>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "core/error.hpp"
#include "specimen/specimen.hpp"
#include "specimen/specimen_cache.hpp"
#include "scenario/scenario.hpp"

namespace creepdem::python {

namespace {

// Keeps the grains where `keep` is true (a boolean numpy array, one entry per grain).
void keep_where(Specimen& s, py::array_t<bool, py::array::c_style | py::array::forcecast> keep) {
    if (keep.ndim() != 1 || static_cast<std::size_t>(keep.shape(0)) != s.size())
        throw InputError("Specimen.keep: expected a boolean array of one entry per grain (" + std::to_string(s.size()) + ")");
    keep_grains(s, std::vector<bool>(keep.data(), keep.data() + keep.shape(0)));
}

}  // namespace

void bind_specimen(py::module_& m) {
    py::class_<Specimen>(m, "Specimen",
                         "A synthetic rock specimen: grains made by genesis, shared by a test series (docs/specimens.md).\n"
                         "Arrays are numpy views of the specimen's own storage [m, kg/m^3]; keep(mask) edits it.")
        .def_readwrite("thickness", &Specimen::thickness, "out-of-plane thickness [m]")
        .def_readwrite("x_min", &Specimen::x_min, "box [m]: the platens of a test are placed on it")
        .def_readwrite("y_min", &Specimen::y_min)
        .def_readwrite("x_max", &Specimen::x_max)
        .def_readwrite("y_max", &Specimen::y_max)
        .def_property_readonly("x", [](py::object self) { return array_view(self.cast<Specimen&>().x, self, true); })
        .def_property_readonly("y", [](py::object self) { return array_view(self.cast<Specimen&>().y, self, true); })
        .def_property_readonly("radius", [](py::object self) { return array_view(self.cast<Specimen&>().radius, self, true); })
        .def_property_readonly("density", [](py::object self) { return array_view(self.cast<Specimen&>().density, self, true); })
        .def_property_readonly("group", [](py::object self) { return array_view(self.cast<Specimen&>().group, self, true); })
        .def_property_readonly("id", [](py::object self) { return array_view(self.cast<Specimen&>().id, self, false); })
        .def("__len__", &Specimen::size)
        .def_property_readonly("width", &Specimen::width, "[m]")
        .def_property_readonly("height", &Specimen::height, "[m]")
        .def("keep", &keep_where, py::arg("mask"),
             "Keeps the grains where mask is True and deletes the others (e.g. to trim a rectangle to a disc).\n"
             "Array views taken before are invalid afterwards: take them again.")
        .def("fit_box", &fit_box_to_grains, "Sets the box to the grains' extent (after keep()).")
        .def("trimmed_to_disc", &trimmed_to_disc, "A copy trimmed to the largest disc centred in the box, box fitted (a Brazilian disc).")
        .def("save", &save_specimen, py::arg("path"), "Writes the specimen CSV and its JSON side file.")
        .def("copy", [](const Specimen& s) { return Specimen(s); });
    m.def("load_specimen", &load_specimen, py::arg("path"), "Reads a saved specimen CSV (with its JSON side file).");
    m.def(
        "obtain_specimen",
        [](const Scenario& sc, bool progress) {
            if (!sc.specimen) throw InputError(sc.file + ": [specimen]: the scenario has no specimen table");
            const SpecimenDef def = *sc.specimen;
            const int threads = sc.world.threads;
            py::gil_scoped_release release;
            return obtain_specimen(def, threads, progress);
        },
        py::arg("scenario"), py::arg("progress") = false,
        "The scenario's specimen: read from its file, or made by [specimen.genesis] and saved there (as `creepdem run`).");
}

}  // namespace creepdem::python
