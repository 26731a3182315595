#include <optional>
#include <string>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "core/error.hpp"
#include "run/run_scenario.hpp"
#include "scenario/scenario.hpp"

namespace creepdem::python {

namespace {

py::dict protocol_dict(const Scenario& s) {
    py::dict d;
    if (const auto* p = std::get_if<UniaxialProtocolDef>(&s.protocol)) {
        d["kind"] = "uniaxial";
        d["strain_rate"] = p->strain_rate;
        d["stop_fraction"] = p->stop_fraction;
        d["max_strain"] = p->max_strain;
        d["max_steps"] = p->max_steps;
        d["ramp_steps"] = p->ramp_steps;
        d["relax_ratio"] = p->relax_ratio;
        d["relax_max_steps"] = p->relax_max_steps;
        d["imbalance_warning"] = p->imbalance_warning;
        d["confining_stress"] = p->confining_stress;
    } else if (const auto* c = std::get_if<CreepProtocolDef>(&s.protocol)) {
        d["kind"] = "creep";
        py::list stages;
        for (const auto& st : c->stages) stages.append(py::dict(py::arg("stress") = st.stress, py::arg("duration") = st.duration));
        d["stages"] = stages;
        d["time_scale"] = c->time_scale;
        d["solver"] = c->solver;
        d["servo_relaxation"] = c->servo_relaxation;
        d["servo_max_velocity"] = c->servo_max_velocity;
        d["hold_tolerance"] = c->hold_tolerance;
        d["failure_strain"] = c->failure_strain;
        d["failure_rate_factor"] = c->failure_rate_factor;
        d["rate_window"] = c->rate_window;
        d["max_steps"] = c->max_steps;
        d["relax_ratio"] = c->relax_ratio;
        d["relax_max_steps"] = c->relax_max_steps;
        d["confining_stress"] = c->confining_stress;
    } else if (const auto* b = std::get_if<BrazilianProtocolDef>(&s.protocol)) {
        d["kind"] = "brazilian";
        d["strain_rate"] = b->strain_rate;
        d["stop_fraction"] = b->stop_fraction;
        d["max_strain"] = b->max_strain;
        d["max_steps"] = b->max_steps;
        d["ramp_steps"] = b->ramp_steps;
        d["relax_ratio"] = b->relax_ratio;
        d["relax_max_steps"] = b->relax_max_steps;
    } else {
        const auto& settle = std::get<SettleProtocolDef>(s.protocol);
        d["kind"] = "settle";
        d["duration"] = settle.duration;
        d["max_steps"] = settle.max_steps;
        d["stop_unbalanced_ratio"] = settle.stop_unbalanced_ratio;
        d["min_duration"] = settle.min_duration;
    }
    return d;
}

}  // namespace

void bind_scenario(py::module_& m) {
    py::class_<Scenario>(m, "Scenario",
                         "A run as a scenario file describes it (docs/scenario.md), read and checked before anything runs.\n"
                         "Make one with read_scenario(path), parse_scenario(text) or scenario_from_dict(d).")
        .def_readonly("name", &Scenario::name)
        .def_readonly("file", &Scenario::file, "the file it was read from (or the name given to parse_scenario)")
        .def_readonly("text", &Scenario::text, "the TOML text it was read from")
        .def_readwrite("seed", &Scenario::seed)
        .def_property(
            "output_dir", [](const Scenario& s) { return s.output.dir; },
            [](Scenario& s, const std::filesystem::path& dir) { s.output.dir = dir; }, "[output] dir")
        .def_property(
            "threads", [](const Scenario& s) { return s.world.threads; },
            [](Scenario& s, int threads) {
                if (threads < 0) throw InputError("threads: expected 0 (all cores) or a positive count");
                s.world.threads = threads;
            },
            "[simulation] threads: 0 = all cores; results are bit-identical for any count")
        .def_property(
            "history_every", [](const Scenario& s) { return s.output.history_every; },
            [](Scenario& s, std::uint64_t n) {
                if (n == 0) throw InputError("history_every: expected a positive step count");
                s.output.history_every = n;
            },
            "[output] history_every: steps between history rows")
        .def_property(
            "vtk", [](const Scenario& s) { return s.output.vtk; }, [](Scenario& s, bool on) { s.output.vtk = on; },
            "[output] vtk: write ParaView snapshots")
        .def_property_readonly("kind", [](const Scenario& s) { return protocol_dict(s)["kind"]; }, "[protocol] kind")
        .def_property_readonly("protocol", &protocol_dict,
                               "The [protocol] table as read (defaults filled in): a dict, SI units.")
        .def("__repr__", [](const Scenario& s) { return "<creepdem.Scenario '" + s.name + "' from " + s.file + ">"; });

    m.def("read_scenario", &read_scenario, py::arg("path"), py::arg("overrides") = std::vector<std::string>{},
          "Reads and checks a scenario file; raises InputError naming the file, line, key and what was expected. "
          "`overrides`: 'dotted.key=value' strings applied first, as `creepdem run --set` does.");
    m.def("parse_scenario", &parse_scenario, py::arg("text"), py::arg("file") = "<text>",
          py::arg("overrides") = std::vector<std::string>{},
          "Reads a scenario from TOML text; `file` names it in error messages; `overrides` as in read_scenario.");
    m.def(
        "run_scenario",
        [](Scenario sc, std::optional<std::filesystem::path> out_dir, std::optional<int> threads,
           std::optional<std::uint64_t> max_steps, bool progress, bool pictures) {
            RunOverrides o;
            o.out_dir = out_dir;
            o.threads = threads;
            o.max_steps = max_steps;
            o.progress = progress;
            o.pictures = pictures;
            py::gil_scoped_release release;
            return run_scenario(std::move(sc), o);
        },
        py::arg("scenario"), py::arg("out_dir") = py::none(), py::arg("threads") = py::none(),
        py::arg("max_steps") = py::none(), py::arg("progress") = false, py::arg("pictures") = true,
        "Runs the scenario's protocol exactly as `creepdem run` does (same outputs); returns 0.\n"
        "Raises SimulationError when the run fails (after writing what it has).");
}

}  // namespace creepdem::python
