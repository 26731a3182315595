#include "bindings.hpp"

#include "core/error.hpp"
#include "core/interrupt.hpp"

namespace creepdem::python {

void check_python_signals() {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

void bind_errors(py::module_& m) {
    // InputError is a ValueError, SimulationError a RuntimeError: what Python code already catches.
    static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
    static py::exception<SimulationError> simulation_error(m, "SimulationError", PyExc_RuntimeError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const InputError& e) {
            input_error(e.what());
        } catch (const SimulationError& e) {
            simulation_error(e.what());
        }
    });
}

}  // namespace creepdem::python

PYBIND11_MODULE(_creepdem, m) {
    using namespace creepdem::python;
    m.doc() = "creepdem: DEM simulation of rock creep (Burger's Bonded Model). See docs/python.md.";
    bind_errors(m);
    bind_scenario(m);
    bind_specimen(m);
    bind_world(m);
    bind_lab_test(m);
    bind_analytic(m);
    bind_lab_fit(m);
    // Ctrl-C in a genesis (obtain_specimen) raises KeyboardInterrupt, as in a run (docs/python.md).
    creepdem::set_host_interrupt_poll(check_python_signals);
}
