// creepdem.lab: laboratory creep curves from Python (docs/calibration.md): read a lab CSV, and fit the
// Burgers model or the BBM to a staged curve given as numpy arrays, as `creepdem fit` does.
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "core/error.hpp"
#include "lab/creep_fit.hpp"
#include "lab/lab_curve.hpp"
#include "lab/load_stages.hpp"

namespace creepdem::python {

namespace {

using Values = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The curve from three arrays, checked as the CSV reader checks a file: one length, finite values,
// strictly increasing times; errors name the array and the index.
lab::LabCurve curve_from_arrays(const Values& time, const Values& stress, const Values& strain) {
    const auto n = static_cast<std::size_t>(time.size());
    if (time.ndim() != 1 || stress.ndim() != 1 || strain.ndim() != 1)
        throw InputError("fit_creep: time, stress and strain: expected one-dimensional arrays");
    if (static_cast<std::size_t>(stress.size()) != n || static_cast<std::size_t>(strain.size()) != n)
        throw InputError(fmt::format("fit_creep: time, stress and strain: expected arrays of one length, got {}, {} and {}", n,
                                     stress.size(), strain.size()));
    lab::LabCurve c;
    c.source = "<arrays>";
    c.time_column = "time";
    c.stress_column = "stress";
    c.strain_column = "strain";
    c.time.assign(time.data(), time.data() + n);
    c.stress.assign(stress.data(), stress.data() + n);
    c.strain.assign(strain.data(), strain.data() + n);
    for (std::size_t k = 0; k < n; ++k) {
        c.line_numbers.push_back(k);  // no file: where a report names a line, it is the array index
        for (const auto& [name, v] : {std::pair{"time", c.time[k]}, {"stress", c.stress[k]}, {"strain", c.strain[k]}})
            if (!std::isfinite(v)) throw InputError(fmt::format("fit_creep: {}[{}] = {}: expected a finite number", name, k, v));
        if (k > 0 && !(c.time[k] > c.time[k - 1]))
            throw InputError(fmt::format("fit_creep: time[{}] = {:g} s after time[{}] = {:g} s: expected strictly increasing times",
                                         k, c.time[k], k - 1, c.time[k - 1]));
    }
    return c;
}

lab::ModelKind model_kind(const std::string& name) {
    if (name == "burgers") return lab::ModelKind::Burgers;
    if (name == "bbm") return lab::ModelKind::Bbm;
    throw InputError("fit_creep: model = '" + name + "': expected \"burgers\" or \"bbm\"");
}

py::dict errors_dict(const lab::ErrorStats& e) {
    return py::dict(py::arg("count") = e.count, py::arg("mean_relative") = e.mean_relative,
                    py::arg("max_relative") = e.max_relative, py::arg("rms_absolute") = e.rms_absolute,
                    py::arg("max_absolute") = e.max_absolute);
}

py::dict fit_dict(const lab::StagedCurve& staged, const lab::FitResult& f) {
    py::dict parameters, errors, units;
    for (std::size_t k = 0; k < f.names.size(); ++k) {
        const auto i = static_cast<Eigen::Index>(k);
        parameters[py::str(f.names[k])] = f.values(i);
        errors[py::str(f.names[k])] = f.standard_errors(i);
        units[py::str(f.names[k])] = f.units[k];
    }
    py::array_t<double> correlation({f.correlation.rows(), f.correlation.cols()});
    for (Eigen::Index r = 0; r < f.correlation.rows(); ++r)
        for (Eigen::Index c = 0; c < f.correlation.cols(); ++c) correlation.mutable_at(r, c) = f.correlation(r, c);
    py::list stages;
    for (const lab::LabStage& s : staged.stages) {
        py::dict d(py::arg("number") = s.number, py::arg("stress") = s.stress, py::arg("start_time") = s.start_time,
                   py::arg("end_time") = s.end_time, py::arg("first_row") = s.first_row, py::arg("last_row") = s.last_row);
        for (const lab::StageErrors& e : f.stage_errors)
            if (e.stage == s.number) {
                d["fitted"] = e.fitted;
                d["errors"] = errors_dict(e.stats);
            }
        stages.append(d);
    }
    return py::dict(py::arg("model") = lab::model_name(f.model), py::arg("parameters") = parameters,
                    py::arg("standard_errors") = errors, py::arg("units") = units, py::arg("correlation") = correlation,
                    py::arg("identifiable") = f.identifiable, py::arg("residual_sigma") = f.residual_sigma,
                    py::arg("model_strain") = array_copy(f.model_strain), py::arg("errors") = errors_dict(f.errors),
                    py::arg("stages") = stages, py::arg("starts") = f.starts, py::arg("status") = f.status);
}

}  // namespace

void bind_lab_fit(py::module_& m) {
    py::module_ l = m.def_submodule("lab", "Laboratory creep curves (docs/calibration.md): read a lab CSV, fit the Burgers model or\n"
                                           "the BBM to a staged curve, as `creepdem fit` does. SI units: s, Pa, strain as a fraction.");
    l.def(
        "read_curve",
        [](const std::filesystem::path& path, const std::string& time_unit, const std::string& stress_unit,
           const std::string& strain_unit) {
            const lab::LabCurve c = lab::read_lab_curve(path, {time_unit, stress_unit, strain_unit});
            return py::dict(py::arg("time") = array_copy(c.time), py::arg("stress") = array_copy(c.stress),
                            py::arg("strain") = array_copy(c.strain));
        },
        py::arg("path"), py::arg("time_unit") = "", py::arg("stress_unit") = "", py::arg("strain_unit") = "",
        "A lab creep curve from CSV (columns by name with their unit, e.g. time_h, stress_MPa, strain_percent; a\n"
        "bare name takes its unit from time_unit, stress_unit, strain_unit): {time [s], stress [Pa], strain [-]}.");
    l.def(
        "fit_creep",
        [](const Values& time, const Values& stress, const Values& strain, const std::string& model, int stage,
           double stage_tolerance, std::size_t min_stage_rows) {
            lab::FitOptions options;
            options.model = model_kind(model);
            options.stage = stage;
            const lab::StagedCurve staged =
                lab::detect_stages(curve_from_arrays(time, stress, strain), {stage_tolerance, min_stage_rows});
            const lab::FitResult f = [&] {
                py::gil_scoped_release release;
                return lab::fit_creep_model(staged, options);
            }();
            return fit_dict(staged, f);
        },
        py::arg("time"), py::arg("stress"), py::arg("strain"), py::arg("model") = "burgers", py::arg("stage") = 0,
        py::arg("stage_tolerance") = 0.05, py::arg("min_stage_rows") = 3,
        "Least-squares fit of the Burgers model (E1, eta1, E2, eta2) or the BBM (and E3) to a staged creep curve:\n"
        "time [s], stress [Pa], strain [-] as arrays (lab.read_curve gives them). Stages are found from the stress\n"
        "(stage_tolerance: a fraction of the largest |stress|; shorter runs than min_stage_rows are load ramps);\n"
        "stage = k fits only stage k, 0 all at once (Boltzmann superposition). Returns a dict: model, parameters,\n"
        "standard_errors and units by name (SI), correlation (of the log-parameters), identifiable, residual_sigma,\n"
        "model_strain (at every row), errors, stages (number, stress, start_time, end_time, rows, fitted, errors),\n"
        "starts, status.");
}

}  // namespace creepdem::python
