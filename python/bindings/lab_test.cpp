#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "core/error.hpp"
#include "protocols/rock_setup.hpp"
#include "protocols/stages/consolidate.hpp"
#include "protocols/stages/lab_test.hpp"
#include "protocols/stages/physical_time_creep.hpp"
#include "protocols/stages/relax.hpp"
#include "protocols/stages/strain_hold.hpp"
#include "protocols/stages/strain_ramp.hpp"
#include "protocols/stages/stress_hold.hpp"
#include "protocols/stages/unload.hpp"
#include "protocols/uniaxial.hpp"

namespace creepdem::python {

namespace {

// A LabTest with what it refers to: the scenario (the recorder keeps a reference) and the rock.
class PyLabTest {
public:
    PyLabTest(const Scenario& sc, const Specimen& sp, std::optional<std::filesystem::path> out_dir,
              std::vector<std::string> columns, double time_scale, std::optional<double> viscosity_divisor, bool side_walls,
              bool progress, bool pictures)
        : scenario_(std::make_unique<Scenario>(sc)),
          rock_(std::make_unique<RockWorld>(make_rock_world(*scenario_, sp, viscosity_divisor.value_or(time_scale), side_walls))),
          options_{out_dir.value_or(sc.output.dir), sc.output.flush_seconds, sc.output.vtk, progress, pictures, std::nullopt, nullptr},
          test_(std::make_unique<LabTest>(*rock_, *scenario_, options_, std::move(columns),
                                          LabTest::Settings{sc.output.history_every, sc.output.snapshot_every, time_scale, sc.output.vtk_frames})) {
        if (!(time_scale > 0.0)) throw InputError("LabTest: time_scale: expected a positive number");
        test_->set_interrupt_check(check_python_signals);
    }
    LabTest& test() { return *test_; }
    RockWorld& rock() { return *rock_; }
    const RecorderOptions& options() const { return options_; }

private:
    std::unique_ptr<Scenario> scenario_;
    std::unique_ptr<RockWorld> rock_;
    RecorderOptions options_;
    std::unique_ptr<LabTest> test_;
};

template <class F>
auto released(F&& f) {
    py::gil_scoped_release release;
    return f();
}

py::dict history_columns(const HistoryTable& h) {
    py::dict d;
    for (std::size_t c = 0; c < h.num_columns(); ++c) {
        const auto col = h.column(c);
        py::array_t<double> a(static_cast<py::ssize_t>(col.size()));
        std::copy(col.begin(), col.end(), a.mutable_data());
        d[py::str(h.column_names()[c])] = a;
    }
    return d;
}

// What an on_sample observer is given after each history row of a stage: the step, the physical time
// [s], the gauges, the crack count and the row itself, {column: value}.
py::dict sample_dict(LabTest& test) {
    const LabTest::LastSample& last = test.last_sample();
    py::dict d;
    d["step"] = last.step;
    d["physical_time"] = last.physical_time;
    d["axial_strain"] = last.gauges.axial_strain;
    d["axial_stress"] = last.gauges.axial_stress;
    d["lateral_strain"] = last.gauges.lateral_strain;
    d["cracks"] = last.cracks;
    const HistoryTable& h = test.history();
    if (h.num_rows() > 0)
        for (std::size_t c = 0; c < h.num_columns(); ++c) d[py::str(h.column_names()[c])] = h.column(c).back();
    return d;
}

// A stage's on_sample: on_sample(sample_dict) after each history row the stage adds (with the GIL), and
// nothing once the stage has ended, however it ended. An exception raised by on_sample stops the stage
// there, at a step boundary, as Ctrl-C does.
class StageObserver {
public:
    StageObserver(LabTest& test, const py::object& on_sample) : test_(test) {
        if (!on_sample.is_none())
            test_.set_sample_observer([&test, &on_sample] {
                py::gil_scoped_acquire gil;
                on_sample(sample_dict(test));
            });
    }
    ~StageObserver() { test_.set_sample_observer({}); }
    StageObserver(const StageObserver&) = delete;
    StageObserver& operator=(const StageObserver&) = delete;

private:
    LabTest& test_;
};

// The strain ramps' observer (at the ramp's periodic samples): sample_dict plus new_peak and peak_stress.
RampObserver ramp_observer(LabTest& test, const py::object& on_sample) {
    if (on_sample.is_none()) return {};
    return [&test, &on_sample](const RampSample& s) {
        py::gil_scoped_acquire gil;
        py::dict d = sample_dict(test);
        d["new_peak"] = s.new_peak;
        d["peak_stress"] = s.so_far.peak_stress;
        on_sample(d);
    };
}

constexpr const char* kOnSample =
    "\non_sample(dict), when given, is called after each history row of the stage with step, physical_time [s],\n"
    "axial_strain, axial_stress [Pa], lateral_strain, cracks and the row's columns (test.world is live then);\n"
    "an exception it raises stops the stage there.";

const std::vector<std::string> kDefaultColumns = {"physical_time", "stage", "target_stress", "axial_strain",
                                                  "axial_stress", "lateral_strain", "stress_error", "strain_rate",
                                                  "cracks_tension", "cracks_shear", "cracks"};

}  // namespace

void bind_lab_test(py::module_& m) {
    py::enum_<RelaxStop>(m, "RelaxStop").value("EQUILIBRIUM", RelaxStop::Equilibrium).value("STEP_LIMIT", RelaxStop::StepLimit);
    py::enum_<RampStop>(m, "RampStop")
        .value("POST_PEAK", RampStop::PostPeak)
        .value("MAX_STRAIN", RampStop::MaxStrain)
        .value("STEP_LIMIT", RampStop::StepLimit)
        .value("CASCADE", RampStop::Cascade);
    py::enum_<HoldStop>(m, "HoldStop").value("DONE", HoldStop::Done).value("STEP_LIMIT", HoldStop::StepLimit).value("FAILURE", HoldStop::Failure);
    py::enum_<ConsolidateStop>(m, "ConsolidateStop")
        .value("CONSOLIDATED", ConsolidateStop::Consolidated)
        .value("STEP_LIMIT", ConsolidateStop::StepLimit);
    py::enum_<UnloadStop>(m, "UnloadStop").value("UNLOADED", UnloadStop::Unloaded).value("STEP_LIMIT", UnloadStop::StepLimit);
    py::enum_<CreepFailureKind>(m, "CreepFailureKind")
        .value("FAILURE_STRAIN", CreepFailureKind::FailureStrain)
        .value("ACCELERATED_CREEP", CreepFailureKind::AcceleratedCreep)
        .value("SERVO_LOST", CreepFailureKind::ServoLost)
        .value("CASCADE", CreepFailureKind::Cascade)
        .value("NO_EQUILIBRIUM", CreepFailureKind::NoEquilibrium);

    py::class_<RelaxResult>(m, "RelaxResult")
        .def_readonly("stop", &RelaxResult::stop)
        .def_readonly("steps", &RelaxResult::steps)
        .def_readonly("unbalanced_ratio", &RelaxResult::unbalanced_ratio);
    py::class_<StrainRampResult>(m, "StrainRampResult")
        .def_readonly("stop", &StrainRampResult::stop)
        .def_readonly("steps", &StrainRampResult::steps)
        .def_readonly("peak_stress", &StrainRampResult::peak_stress, "[Pa]")
        .def_readonly("strain_at_peak", &StrainRampResult::strain_at_peak)
        .def_readonly("cracks_at_peak", &StrainRampResult::cracks_at_peak)
        .def_readonly("max_imbalance_pre_peak", &StrainRampResult::max_imbalance_pre_peak)
        .def_readonly("first_row", &StrainRampResult::first_row)
        .def_readonly("last_row", &StrainRampResult::last_row);
    py::class_<CreepFailure>(m, "CreepFailure")
        .def_readonly("kind", &CreepFailure::kind)
        .def_readonly("reason", &CreepFailure::reason)
        .def_readonly("stage", &CreepFailure::stage)
        .def_readonly("time", &CreepFailure::time, "physical time [s]");
    py::class_<CreepStageRecord>(m, "CreepStageRecord")
        .def_readonly("index", &CreepStageRecord::index)
        .def_readonly("stress", &CreepStageRecord::stress, "[Pa]")
        .def_readonly("duration", &CreepStageRecord::duration, "[s]")
        .def_readonly("start_time", &CreepStageRecord::start_time, "[s]")
        .def_readonly("first_row", &CreepStageRecord::first_row)
        .def_readonly("held_row", &CreepStageRecord::held_row)
        .def_readonly("last_row", &CreepStageRecord::last_row)
        .def_readonly("cracks_before", &CreepStageRecord::cracks_before)
        .def_readonly("cracks_after", &CreepStageRecord::cracks_after)
        .def_readonly("held", &CreepStageRecord::held);
    py::class_<StressHoldResult>(m, "StressHoldResult")
        .def_readonly("stop", &StressHoldResult::stop)
        .def_readonly("record", &StressHoldResult::record)
        .def_readonly("failure", &StressHoldResult::failure);
    py::class_<StrainHoldResult>(m, "StrainHoldResult")
        .def_readonly("stop", &StrainHoldResult::stop)
        .def_readonly("steps", &StrainHoldResult::steps)
        .def_readonly("stress_at_start", &StrainHoldResult::stress_at_start, "[Pa]")
        .def_readonly("stress_at_end", &StrainHoldResult::stress_at_end, "[Pa]")
        .def_readonly("first_row", &StrainHoldResult::first_row)
        .def_readonly("last_row", &StrainHoldResult::last_row);
    py::class_<UnloadResult>(m, "UnloadResult")
        .def_readonly("stop", &UnloadResult::stop)
        .def_readonly("steps", &UnloadResult::steps)
        .def_readonly("stress_at_end", &UnloadResult::stress_at_end, "[Pa]")
        .def_readonly("strain_at_end", &UnloadResult::strain_at_end)
        .def_readonly("first_row", &UnloadResult::first_row)
        .def_readonly("last_row", &UnloadResult::last_row);

    py::class_<ConsolidateResult>(m, "ConsolidateResult")
        .def_readonly("stop", &ConsolidateResult::stop)
        .def_readonly("steps", &ConsolidateResult::steps)
        .def_readonly("axial_stress", &ConsolidateResult::axial_stress, "[Pa]")
        .def_readonly("lateral_stress", &ConsolidateResult::lateral_stress, "[Pa]")
        .def_readonly("first_row", &ConsolidateResult::first_row)
        .def_readonly("last_row", &ConsolidateResult::last_row);
    py::class_<PhysicalTimeHoldResult>(m, "PhysicalTimeHoldResult")
        .def_readonly("stop", &PhysicalTimeHoldResult::stop)
        .def_readonly("record", &PhysicalTimeHoldResult::record)
        .def_readonly("failure", &PhysicalTimeHoldResult::failure)
        .def_readonly("steps", &PhysicalTimeHoldResult::steps, "creep steps taken")
        .def_readonly("rejected", &PhysicalTimeHoldResult::rejected)
        .def_readonly("events", &PhysicalTimeHoldResult::events, "bond-failure events located in time")
        .def_readonly("cycles", &PhysicalTimeHoldResult::cycles, "FIRE cycles of the creep steps")
        .def_readonly("load_cycles", &PhysicalTimeHoldResult::load_cycles)
        .def_readonly("cascade_cycles", &PhysicalTimeHoldResult::cascade_cycles);
    py::class_<PhysicalTimeCreep>(m, "PhysicalTimeCreep",
                                  "Creep in physical time on a LabTest (LabTest.physical_time_creep()): exact exponential\n"
                                  "Burgers steps between FIRE equilibrium solves, bond failures located in time.")
        .def(
            "hold",
            [](PhysicalTimeCreep& c, double stress, double duration, const py::object& on_sample) {
                if (!(stress > 0.0)) throw InputError("hold: stress: expected a positive stress [Pa]");
                if (!(duration > 0.0)) throw InputError("hold: duration: expected a positive duration [s]");
                const StageObserver observer(c.test(), on_sample);
                return released([&] { return c.hold(stress, duration); });
            },
            py::arg("stress"), py::arg("duration"), py::arg("on_sample") = py::none(),
            (std::string("Holds the axial stress [Pa] for duration [s] of physical time: the load change from the previous hold's\n"
             "stress (clock frozen), then creep steps; a load stage of the history's stage column.") + kOnSample).c_str())
        .def(
            "strain_ramp",
            [](PhysicalTimeCreep& c, double rate, double max_strain, double stop_fraction, std::uint64_t max_steps,
               double strain_increment, double event_strain_tolerance, const py::object& on_sample) {
                if (!(rate > 0.0)) throw InputError("strain_ramp: strain_rate: expected a positive rate [1/s]");
                if (!(strain_increment > 0.0 && strain_increment <= 0.01))
                    throw InputError("strain_ramp: strain_increment: expected a strain in (0, 0.01]");
                if (!(event_strain_tolerance > 0.0 && event_strain_tolerance <= 0.01))
                    throw InputError("strain_ramp: event_strain_tolerance: expected a strain in (0, 0.01]");
                return released([&] {
                    return c.strain_ramp({rate, 0, max_strain, stop_fraction, max_steps},
                                         {strain_increment, event_strain_tolerance}, ramp_observer(c.test(), on_sample));
                });
            },
            py::arg("strain_rate"), py::arg("max_strain") = 0.05, py::arg("stop_fraction") = 0.7, py::arg("max_steps") = 0,
            py::arg("strain_increment") = 2e-5, py::arg("event_strain_tolerance") = 1e-6, py::arg("on_sample") = py::none(),
            "Platens approach at strain_rate [1/s] in physical time (docs/uniaxial-physical-time.md): loading steps of at\n"
            "most strain_increment with a creep step over each, bond failures located in time; stops as LabTest.strain_ramp\n"
            "(max_steps counts loading steps). Returns the same StrainRampResult. on_sample(dict) as LabTest.strain_ramp's.")
        .def_property_readonly("time", &PhysicalTimeCreep::time, "physical time [s]")
        .def_property_readonly("shortest_viscous_time", &PhysicalTimeCreep::shortest_viscous_time, "[s]")
        .def_property_readonly("wave_transit_time", &PhysicalTimeCreep::wave_transit_time, "[s]")
        .def_property_readonly("total_cycles", &PhysicalTimeCreep::total_cycles);

    py::class_<PyLabTest>(m, "LabTest",
                          "A specimen in a load frame: two platens on its box, the scenario's contact models and bonds\n"
                          "(the Burger's Bonded Model when [contacts.creep] is given), its record in out_dir. A test is a\n"
                          "sequence of stages: relax, strain_ramp, stress_hold, strain_hold, unload (docs/python.md).\n"
                          "History columns by name: gauges (LabTest.gauge_names()) or stage values (e.g. strain_rate).")
        .def(py::init<const Scenario&, const Specimen&, std::optional<std::filesystem::path>, std::vector<std::string>, double,
                      std::optional<double>, bool, bool, bool>(),
             py::arg("scenario"), py::arg("specimen"), py::arg("out_dir") = py::none(), py::arg("columns") = kDefaultColumns,
             py::arg("time_scale") = 1.0, py::arg("viscosity_divisor") = py::none(), py::arg("side_walls") = false,
             py::arg("progress") = false, py::arg("pictures") = false,
             "time_scale: physical seconds per simulated second of the explicit stages (viscosities are divided by\n"
             "viscosity_divisor, time_scale unless given). side_walls: two servo-controlled side walls for a confining\n"
             "stress (consolidate, set_confinement).")
        .def_static("gauge_names", &LabTest::gauge_names)
        .def_property_readonly("world", [](PyLabTest& t) -> World& { return t.rock().world; }, py::return_value_policy::reference_internal)
        .def_property_readonly("bonds", [](PyLabTest& t) { return t.rock().bonds; }, "parallel bonds installed")
        .def_property_readonly("creep_contacts", [](PyLabTest& t) { return t.rock().creep_contacts; })
        .def_property_readonly("area", [](PyLabTest& t) { return t.rock().area; }, "loaded section W0 t [m^2]")
        .def_property_readonly("height", [](PyLabTest& t) { return t.rock().h0; }, "reference platen gap H0 [m]")
        .def_property_readonly("top", [](PyLabTest& t) { return t.rock().top; }, "wall index of the top platen")
        .def_property_readonly("bottom", [](PyLabTest& t) { return t.rock().bottom; }, "wall index of the bottom platen")
        .def_property_readonly("physical_time", [](PyLabTest& t) { return t.test().physical_time(); }, "[s]")
        .def("gauges", [](PyLabTest& t) {
            const RockGauges g = read_gauges(t.rock());
            return py::dict(py::arg("axial_strain") = g.axial_strain, py::arg("axial_stress") = g.axial_stress,
                            py::arg("lateral_strain") = g.lateral_strain, py::arg("top_force") = g.top_force,
                            py::arg("bottom_force") = g.bottom_force);
        }, "The gauges now: strains (compression > 0), stress [Pa], platen forces [N] (> 0 in compression).")
        .def("sample", [](PyLabTest& t) { t.test().sample(); }, "Adds one history row.")
        .def("snapshot", [](PyLabTest& t) { t.test().snapshot(); }, "Writes one VTK snapshot (ParaView series in out_dir).")
        .def_property_readonly("history", [](PyLabTest& t) { return history_columns(t.test().history()); },
                               "The history so far: {column: numpy array} (pandas.DataFrame(test.history) reads it).")
        .def(
            "relax",
            [](PyLabTest& t, double ratio, std::uint64_t max_steps) {
                return released([&] { return relax(t.test(), {ratio, max_steps}); });
            },
            py::arg("unbalanced_ratio") = 1e-3, py::arg("max_steps") = 20000,
            "Platens still until the unbalanced-force ratio is below unbalanced_ratio; the gauges then take the\n"
            "relaxed state as their reference. It adds no history row (call sample() after it for one).")
        .def(
            "strain_ramp",
            [](PyLabTest& t, double rate, std::uint64_t ramp_steps, double max_strain, double stop_fraction,
               std::uint64_t max_steps, const py::object& on_sample) {
                if (!(rate > 0.0)) throw InputError("strain_ramp: strain_rate: expected a positive rate [1/s]");
                const RampObserver observer = ramp_observer(t.test(), on_sample);
                return released([&] {
                    return strain_ramp(t.test(), {rate, ramp_steps, max_strain, stop_fraction, max_steps}, observer);
                });
            },
            py::arg("strain_rate"), py::arg("ramp_steps") = 2000, py::arg("max_strain") = 0.05, py::arg("stop_fraction") = 0.7,
            py::arg("max_steps") = 0, py::arg("on_sample") = py::none(),
            "Platens approach at strain_rate [1/s] until the stress falls below stop_fraction x peak after the peak\n"
            "(0: never), max_strain, or max_steps (0: no limit). on_sample(dict) is called at each periodic history sample\n"
            "of the ramp with step, physical_time [s], axial_strain, axial_stress [Pa], lateral_strain, cracks, the row's\n"
            "columns, new_peak and peak_stress [Pa] (test.world is live); an exception it raises stops the ramp there.")
        .def(
            "stress_hold",
            [](PyLabTest& t, double stress, double duration, double servo_relaxation, double servo_max_velocity,
               double hold_tolerance, double failure_strain, double failure_rate_factor, std::uint64_t rate_window,
               const py::object& on_sample) {
                if (!(stress > 0.0)) throw InputError("stress_hold: stress: expected a positive stress [Pa]");
                if (!(duration > 0.0)) throw InputError("stress_hold: duration: expected a positive duration [s]");
                StressHold s{stress, duration, {servo_relaxation, servo_max_velocity}, hold_tolerance, failure_strain,
                             failure_rate_factor, rate_window, 0};
                const StageObserver observer(t.test(), on_sample);
                return released([&] { return stress_hold(t.test(), s); });
            },
            py::arg("stress"), py::arg("duration"), py::arg("servo_relaxation") = 0.5, py::arg("servo_max_velocity") = 0.5,
            py::arg("hold_tolerance") = 0.02, py::arg("failure_strain") = 0.05, py::arg("failure_rate_factor") = 10.0,
            py::arg("rate_window") = 10, py::arg("on_sample") = py::none(),
            (std::string("The top platen's servo holds stress [Pa] for duration [s] of physical time (explicit, time-scaled), with\n"
             "creep failure detection; a load stage of the history's stage column.") + kOnSample).c_str())
        .def(
            "strain_hold",
            [](PyLabTest& t, double duration, std::uint64_t max_steps, const py::object& on_sample) {
                const StageObserver observer(t.test(), on_sample);
                return released([&] { return strain_hold(t.test(), {duration, max_steps}); });
            },
            py::arg("duration"), py::arg("max_steps") = 0, py::arg("on_sample") = py::none(),
            (std::string("Platens still for duration [s] of physical time (stress relaxation).") + kOnSample).c_str())
        .def(
            "unload",
            [](PyLabTest& t, double rate, double to_stress, std::uint64_t max_steps, const py::object& on_sample) {
                if (!(rate > 0.0)) throw InputError("unload: strain_rate: expected a positive rate [1/s]");
                const StageObserver observer(t.test(), on_sample);
                return released([&] { return unload(t.test(), {rate, to_stress, max_steps}); });
            },
            py::arg("strain_rate"), py::arg("to_stress") = 0.0, py::arg("max_steps") = 0, py::arg("on_sample") = py::none(),
            (std::string("Platens apart at strain_rate [1/s] until the axial stress is at or below to_stress [Pa].") + kOnSample).c_str())
        .def(
            "consolidate",
            [](PyLabTest& t, double stress, double tolerance, double unbalanced_ratio, std::uint64_t max_steps,
               const py::object& on_sample) {
                if (!(stress > 0.0)) throw InputError("consolidate: stress: expected a positive stress [Pa]");
                const StageObserver observer(t.test(), on_sample);
                return released([&] { return consolidate(t.test(), {stress, {0.5, 0.5}, tolerance, unbalanced_ratio, max_steps}); });
            },
            py::arg("stress"), py::arg("tolerance") = 0.02, py::arg("unbalanced_ratio") = 1e-3, py::arg("max_steps") = 200000,
            py::arg("on_sample") = py::none(),
            (std::string("Isotropic consolidation to stress [Pa]: top platen and side walls under the servo (needs side_walls=True);\n"
             "the confinement stays on for the stages that follow, the strains count from here.") + kOnSample).c_str())
        .def(
            "set_confinement",
            [](PyLabTest& t, double stress) { t.test().set_confinement({stress, {0.5, 0.5}}); }, py::arg("stress"),
            "Holds a lateral stress [Pa] with the side walls' servo from the next step on (needs side_walls=True).")
        .def("release_confinement", [](PyLabTest& t) { t.test().release_confinement(); },
             "No confining stress from the next step on: the side walls stop where they are (set_confinement holds one again).")
        .def_property_readonly("lateral_stress", [](PyLabTest& t) { return t.test().lateral_stress(); },
                               "mean normal stress of the side walls [Pa]")
        .def(
            "physical_time_creep",
            [](PyLabTest& t, double rate_tolerance, double equilibrium_tolerance, double event_time_tolerance,
               double max_step_fraction, double min_step_factor, std::uint64_t max_relaxation_cycles,
               std::uint64_t max_cascade_cycles, double failure_strain, std::uint64_t max_load_solves) {
                const PhysicalTimeSettings s{rate_tolerance,  equilibrium_tolerance, event_time_tolerance, max_step_fraction,
                                             min_step_factor, max_relaxation_cycles, max_cascade_cycles,   failure_strain,
                                             max_load_solves};
                return std::make_unique<PhysicalTimeCreep>(t.test(), s);
            },
            py::keep_alive<0, 1>(), py::arg("rate_tolerance") = 0.025, py::arg("equilibrium_tolerance") = 1e-6,
            py::arg("event_time_tolerance") = 1e-6, py::arg("max_step_fraction") = 0.2, py::arg("min_step_factor") = 1e-4,
            py::arg("max_relaxation_cycles") = 200000, py::arg("max_cascade_cycles") = 2000000, py::arg("failure_strain") = 0.05,
            py::arg("max_load_solves") = 5000,
            "The physical-time creep solver on this test (after relax): checks that the problem is quasi-static\n"
            "(InputError otherwise); its hold(stress, duration) stages run in physical time with real viscosities.")
        .def(
            "finish",
            [](PyLabTest& t, const std::string& status, const std::string& results_json) {
                t.test().recorder().finish(t.rock().world, status, nlohmann::json::parse(results_json));
            },
            py::arg("status"), py::arg("results_json"),
            "Writes history.csv, cracks.csv, the ParaView series and summary.json (results: a JSON object text).");

    m.def(
        "report_uniaxial",
        [](PyLabTest& t, const Scenario& sc, const RelaxResult& relaxed, const StrainRampResult& ramp, double strain_rate,
           double imbalance_warning) {
            const UniaxialReport r = report_uniaxial(t.test(), sc, relaxed, ramp, strain_rate, imbalance_warning);
            return py::module_::import("json").attr("loads")(r.results.dump());
        },
        py::arg("test"), py::arg("scenario"), py::arg("relaxed"), py::arg("ramp"), py::arg("strain_rate"),
        py::arg("imbalance_warning") = 0.1,
        "The results of a uniaxial test composed of relax then strain_ramp, as `creepdem run` writes them in\n"
        "summary.json: UCS, E50, Poisson's ratio, crack initiation, crack totals and pattern, warnings.");
}

}  // namespace creepdem::python
