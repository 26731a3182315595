#include "analytic/bbm.hpp"
#include "analytic/burgers.hpp"
#include "bindings.hpp"

namespace creepdem::python {

namespace {

using Times = py::array_t<double, py::array::c_style | py::array::forcecast>;

template <class F>
py::array_t<double> over_times(const Times& t, F f) {
    py::array_t<double> out(t.request().shape);
    const double* in = t.data();
    double* o = out.mutable_data();
    for (py::ssize_t k = 0; k < t.size(); ++k) o[k] = f(in[k]);
    return out;
}

}  // namespace

void bind_analytic(py::module_& m) {
    py::module_ a = m.def_submodule("analytic", "Closed-form Burgers and Burger's Bonded Model curves (docs/theory/bbm-analytic.md), "
                                                "vectorised over a numpy time array [s]; moduli [Pa], viscosities [Pa s], stress [Pa].");
    a.def(
        "burgers_creep_strain",
        [](const Times& t, double E1, double eta1, double E2, double eta2, double stress) {
            const analytic::BurgersParams p{E1, eta1, E2, eta2};
            analytic::validate(p);
            return over_times(t, [&](double time) { return analytic::burgers_creep_strain(p, stress, time); });
        },
        py::arg("t"), py::arg("E1"), py::arg("eta1"), py::arg("E2"), py::arg("eta2"), py::arg("stress"),
        "Burgers creep strain under constant stress: sigma/E2 + sigma t/eta2 + sigma/E1 (1 - exp(-E1 t/eta1)).");
    a.def(
        "bbm_creep_strain",
        [](const Times& t, double E1, double eta1, double E2, double eta2, double E3, double stress) {
            const analytic::BbmParams p{{E1, eta1, E2, eta2}, E3};
            analytic::validate(p);
            const analytic::BbmCreepSolution s = analytic::bbm_creep_solution(p, stress);
            return over_times(t, [&](double time) { return analytic::bbm_creep_strain(s, time); });
        },
        py::arg("t"), py::arg("E1"), py::arg("eta1"), py::arg("E2"), py::arg("eta2"), py::arg("E3"), py::arg("stress"),
        "Burger's Bonded Model creep strain (the paper's eq 17 with its errata corrected): a Burgers branch in\n"
        "parallel with a spring E3; tends to stress/E3.");
    a.def(
        "bbm_recovery_strain",
        [](const Times& t, double E1, double eta1, double E2, double eta2, double E3, double stress, double load_duration) {
            const analytic::BbmParams p{{E1, eta1, E2, eta2}, E3};
            analytic::validate(p);
            const analytic::BbmCreepSolution s = analytic::bbm_creep_solution(p, stress);
            return over_times(t, [&](double time) { return analytic::bbm_recovery_strain(s, load_duration, time); });
        },
        py::arg("t"), py::arg("E1"), py::arg("eta1"), py::arg("E2"), py::arg("eta2"), py::arg("E3"), py::arg("stress"),
        py::arg("load_duration"), "BBM strain after the load is removed at load_duration (t >= load_duration).");
}

}  // namespace creepdem::python
