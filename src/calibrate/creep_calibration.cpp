#include "calibrate/creep_calibration.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <variant>

#include <fmt/format.h>

#include "calibrate/creep_verification.hpp"
#include "calibrate/calibration_ranks.hpp"
#include "calibrate/parallel_runs.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/json_summary.hpp"
#include "io/text_file.hpp"
#include "lab/compare_report.hpp"
#include "lab/curve_compare.hpp"
#include "lab/synthetic_lab.hpp"
#include "protocols/rock_setup.hpp"
#include "run/run_scenario.hpp"
#include "specimen/specimen_cache.hpp"

namespace creepdem::calibrate {

namespace {

double fit_value(const nlohmann::json& fit, const char* key, const std::string& source) {
    if (!fit.is_object() || !fit.contains(key)) {
        throw InputError(fmt::format("{}: no key \"{}\"; expected a BBM fit.json from `creepdem fit --model bbm` "
                                     "with E1, eta1, E2, eta2 and E3",
                                     source, key));
    }
    const nlohmann::json& entry = fit[key];
    const nlohmann::json& value = entry.is_object() && entry.contains("value") ? entry["value"] : entry;
    if (!value.is_number() || !(value.get<double>() > 0.0) || !std::isfinite(value.get<double>())) {
        throw InputError(fmt::format("{}: \"{}\" must be a finite number > 0 (SI), got {}", source, key, value.dump()));
    }
    return value.get<double>();
}

// Every modulus and stiffness of a spec times s (the ratios between them are kept): the model's
// stiffness-scaling hook (ScalesModuli); a model without one is refused, never skipped.
void scale_moduli(ModelSpec& spec, double s) {
    std::visit([&](auto& params) {
        using M = std::tuple_element_t<model_index_of_params<ModelList, std::decay_t<decltype(params)>>(), ModelList>;
        if constexpr (ScalesModuli<M>) M::scale_moduli(params, s);
        else throw InputError(fmt::format("calibrate-creep cannot scale the stiffness of the contact model '{}'", M::name));
    }, spec);
}

void check_scenario(const Scenario& base) {
    if (!std::holds_alternative<CreepProtocolDef>(base.protocol)) {
        throw InputError(fmt::format("{}: creepdem calibrate-creep needs a [protocol] kind = \"creep\" scenario", base.file));
    }
    if (std::get<CreepProtocolDef>(base.protocol).stages.empty()) {
        throw InputError(fmt::format("{}: [protocol] has no creep stage", base.file));
    }
    if (!std::get<CreepProtocolDef>(base.protocol).stress_ratios.empty()) {
        throw InputError(fmt::format("{}: [protocol] stress_ratios: calibrate-creep fits a creep curve at a known stress; "
                                     "give stresses [Pa]", base.file));
    }
    if (!base.bonding || !std::holds_alternative<ParallelBondModel::Params>(base.bonding->bond)) {
        throw InputError(fmt::format("{}: creepdem calibrate-creep needs a [contacts.bond] parallel_bond", base.file));
    }
    const auto* burgers = base.bonding->creep ? std::get_if<BurgersModel::Params>(&*base.bonding->creep) : nullptr;
    if (burgers == nullptr || !(burgers->maxwell_modulus > 0.0)) {
        throw InputError(fmt::format("{}: creepdem calibrate-creep needs a [contacts.creep] model = \"burgers\" given by "
                                     "kelvin_modulus, kelvin_viscosity, maxwell_modulus and maxwell_viscosity",
                                     base.file));
    }
    if (!(std::get<ParallelBondModel::Params>(base.bonding->bond).bond_effective_modulus > 0.0)) {
        throw InputError(fmt::format("{}: [contacts.bond] needs bond_effective_modulus > 0", base.file));
    }
}

// Share phi of Burgers contacts among the bonded + Burgers contacts of the specimen as built.
double creep_share(const Scenario& base, double time_scale, int threads) {
    if (!base.specimen) throw InputError(fmt::format("{}: creepdem calibrate-creep needs a [specimen]", base.file));
    const Specimen specimen = obtain_specimen(*base.specimen, threads, false);
    const RockWorld rock = make_rock_world(base, specimen, time_scale);
    const double total = static_cast<double>(rock.bonds + rock.creep_contacts);
    if (rock.creep_contacts == 0 || rock.bonds == 0) {
        throw InputError(fmt::format("{}: the specimen has {} Burgers and {} bonded contacts; creep calibration needs "
                                     "both (check creep_group_radius)",
                                     base.file, rock.creep_contacts, rock.bonds));
    }
    return static_cast<double>(rock.creep_contacts) / total;
}

// ARE of the run's stage curve against the fitted BBM at 50 samples of the stage (lab/, section 5).
double stage_curve_error(const std::filesystem::path& history, const CreepTargets& t) {
    lab::SyntheticTest test;
    test.model = t.fit;
    test.stresses = {t.stress};
    test.stage_duration = t.duration;
    test.interval = t.duration / 50.0;
    const lab::StagedCurve staged = lab::detect_stages(lab::synthetic_curve(test));
    return lab::compare_curves(lab::read_sim_history(history), staged, lab::Alignment::FirstStage).overall.mean_relative;
}

// The fit's own average relative error (fit.json of `creepdem fit`), NaN if the file does not carry it.
double fit_error_percent(const std::filesystem::path& fit_file) {
    const auto j = nlohmann::json::parse(read_text_file(fit_file));
    const auto it = j.find("average_relative_error_percent");
    return it != j.end() && it->is_number() ? it->get<double>() : std::numeric_limits<double>::quiet_NaN();
}

// `creepdem compare` of the best run against the laboratory curve (same library calls as
// apps/creepdem/cmd_compare.cpp with --align stage1): table on stdout, compare.json and compare.png
// in `out`; returns the block calibration.json keeps of it.
nlohmann::json compare_best_run(const std::filesystem::path& history, const lab::StagedCurve& staged,
                                const std::filesystem::path& fit_file, const std::filesystem::path& out) {
    const lab::SimCurve sim = lab::read_sim_history(history);
    const lab::CompareResult res = lab::compare_curves(sim, staged, lab::Alignment::FirstStage);
    std::fputs(lab::compare_table(sim, staged, res).c_str(), stdout);
    for (const auto& path : lab::write_compare_outputs(out, sim, staged, res)) {
        std::printf("  wrote %s\n", path.string().c_str());
    }
    const double fit_are = fit_error_percent(fit_file);
    const double dem_are = 100.0 * res.overall.mean_relative;
    std::printf("  average relative error against the laboratory curve: analytic BBM fit %s %%, calibrated DEM run "
                "%.4g %% (%zu of %zu stage rows compared)\n",
                std::isfinite(fit_are) ? fmt::format("{:.4g}", fit_are).c_str() : "n/a", dem_are, res.rows.size(),
                res.rows.size() + res.rows_outside);
    return {{"laboratory", staged.curve.source},
            {"simulation", history.string()},
            {"fit_average_relative_error_percent", json_number(fit_are)},
            {"dem_average_relative_error_percent", json_number(dem_are)},
            {"dem_max_relative_error_percent", json_number(100.0 * res.overall.max_relative)},
            {"rows_compared", res.rows.size()},
            {"rows_outside_simulation", res.rows_outside},
            {"files", {"compare.json", "compare.png"}}};
}

nlohmann::json parameters_json(const DemCreepParameters& p, const Scenario& s) {
    const auto& pb = std::get<ParallelBondModel::Params>(s.bonding->bond);
    return {{"bond", {{"bond_effective_modulus", pb.bond_effective_modulus}, {"effective_modulus", pb.linear.effective_modulus}}},
            {"creep", {{"kelvin_modulus", p.kelvin_modulus},
                       {"kelvin_viscosity", p.kelvin_viscosity},
                       {"maxwell_modulus", p.maxwell_modulus},
                       {"maxwell_viscosity", p.maxwell_viscosity}}}};
}

}  // namespace

analytic::BbmParams read_bbm_fit(const nlohmann::json& fit, const std::string& source) {
    analytic::BbmParams p;
    p.burgers.kelvin_modulus = fit_value(fit, "E1", source);
    p.burgers.kelvin_viscosity = fit_value(fit, "eta1", source);
    p.burgers.maxwell_modulus = fit_value(fit, "E2", source);
    p.burgers.maxwell_viscosity = fit_value(fit, "eta2", source);
    p.bond_modulus = fit_value(fit, "E3", source);
    return p;
}

analytic::BbmParams read_bbm_fit_file(const std::filesystem::path& path) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(read_text_file(path));
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(fmt::format("{}: not JSON: {}", path.string(), e.what()));
    }
    return read_bbm_fit(j, path.string());
}

DemCreepParameters map_bbm_to_dem(const analytic::BbmParams& f, double phi, double a, double v) {
    if (!(phi > 0.0 && phi < 1.0)) throw InputError(fmt::format("share of Burgers contacts must be in (0, 1), got {}", phi));
    DemCreepParameters p;
    p.bond_effective_modulus = a * f.bond_modulus / (1.0 - phi);
    p.kelvin_modulus = a * f.burgers.kelvin_modulus / phi;
    p.maxwell_modulus = a * f.burgers.maxwell_modulus / phi;
    p.kelvin_viscosity = a * v * f.burgers.kelvin_viscosity / phi;
    p.maxwell_viscosity = a * v * f.burgers.maxwell_viscosity / phi;
    return p;
}

Scenario creep_calibration_scenario(const Scenario& base, const DemCreepParameters& p) {
    check_scenario(base);
    Scenario s = base;
    auto& protocol = std::get<CreepProtocolDef>(s.protocol);
    protocol.stages.resize(1);  // short runs: the first stage only
    const double ratio = p.bond_effective_modulus /
                         std::get<ParallelBondModel::Params>(base.bonding->bond).bond_effective_modulus;
    scale_moduli(s.ball_ball, ratio);
    scale_moduli(s.ball_wall, ratio);
    scale_moduli(s.bonding->bond, ratio);
    auto& burgers = std::get<BurgersModel::Params>(*s.bonding->creep);
    burgers.kelvin_modulus = p.kelvin_modulus;
    burgers.kelvin_viscosity = p.kelvin_viscosity;
    burgers.maxwell_modulus = p.maxwell_modulus;
    burgers.maxwell_viscosity = p.maxwell_viscosity;
    return s;
}

int run_creep_calibration(const CreepCalibrationOptions& o) {
    const Scenario base = read_scenario(o.scenario);
    check_scenario(base);
    CreepTargets t = o.targets;
    t.fit = read_bbm_fit_file(o.fit);
    const auto& protocol = std::get<CreepProtocolDef>(base.protocol);
    t.stress = protocol.stages.front().stress;
    t.duration = protocol.stages.front().duration;
    validate(t);
    if (o.lab && o.verify) {  // the verification's stage list and tolerance are checked before any run
        lab_creep_stages(*o.lab);
        if (!(o.match_tolerance > 0.0) || !std::isfinite(o.match_tolerance)) {
            throw InputError(fmt::format("--match-tolerance must be > 0, got {}", o.match_tolerance));
        }
    }
    // Makes the specimen once, before any run: rank 0 under mpirun, the other ranks then read it.
    const bool root = calibration_rank() == 0;
    if (!root) wait_for_all_ranks();
    const double phi = creep_share(base, protocol.time_scale, o.threads);
    if (root) {
        prepare_output_directory(o.out);
        wait_for_all_ranks();
    }

    std::printf("creepdem calibrate-creep: %s to %s\n  stage %.4g MPa for %.4g h (time scale %.3g); share of Burgers "
                "contacts phi = %.4f; tolerance %.3g %%\n",
                o.scenario.string().c_str(), o.fit.string().c_str(), t.stress / 1e6, t.duration / 3600.0,
                protocol.time_scale, phi, 100.0 * t.tolerance);
    const CreepMeasures target = bbm_stage_measures(t.fit, t.stress, t.duration);
    if (o.lab) {
        const lab::LabStage& first = o.lab->stages.front();
        if (std::abs(first.stress - t.stress) > 0.01 * t.stress) {
            std::printf("  note: the scenario's first stage (%.4g MPa) is not the laboratory's stage 1 (%.4g MPa); the "
                        "iteration calibrates on the scenario's\n",
                        t.stress / 1e6, first.stress / 1e6);
        }
    }
    std::printf("  target (fitted BBM): instantaneous strain %.5g %%, creep strain %.5g %%\n",
                100.0 * target.instantaneous_strain, 100.0 * target.creep_strain);
    std::printf("  iter  run  modulus x  viscosity x   inst. [%%]  creep [%%]  inst. err  creep err  curve ARE\n");
    std::fflush(stdout);

    const CreepRuns runs = [&](const std::vector<CreepPoint>& points) {
        return run_concurrently<CreepMeasures>(points.size(), t.jobs, [&](std::size_t i) {
            const CreepPoint& pt = points[i];
            RunOverrides ov;
            ov.out_dir = o.out / fmt::format("run_{}", pt.run);
            ov.threads = o.threads;
            ov.progress = false;
            ov.pictures = false;
            Scenario s = creep_calibration_scenario(base, map_bbm_to_dem(t.fit, phi, pt.modulus_factor, pt.viscosity_factor));
            s.name = fmt::format("{}_creep_calibration_{}", base.name, pt.run);
            const int rc = run_scenario(s, ov);
            if (rc != 0) throw SimulationError(fmt::format("creep calibration run {} exited with code {}", pt.run, rc));
            const auto summary_file = *ov.out_dir / "summary.json";
            const auto summary = nlohmann::json::parse(read_text_file(summary_file));
            const auto& stages = summary.at("results").at("stages");
            if (stages.empty()) throw SimulationError(fmt::format("{}: no creep stage recorded", summary_file.string()));
            CreepMeasures m;
            m.instantaneous_strain = stages[0].at("instantaneous_strain").get<double>();
            m.creep_strain = stages[0].at("creep_strain").get<double>();
            try {  // a report figure, not a measure of the iteration: a run too short to compare is no failure
                m.curve_error = stage_curve_error(*ov.out_dir / "history.csv", t);
            } catch (const InputError&) {
                m.curve_error = std::numeric_limits<double>::quiet_NaN();
            }
            return m;
        });
    };
    nlohmann::json log = nlohmann::json::array();
    const CreepReport report = [&](const CreepStep& st) {
        std::printf("  %4s  %3d  %9.5f  %11.5f  %10.5g  %9.5g  %+8.2f%%  %+8.2f%%  %8.2f%%\n",
                    st.iteration > 0 ? std::to_string(st.iteration).c_str() : "jac", st.run, st.modulus_factor,
                    st.viscosity_factor, 100.0 * st.measured.instantaneous_strain, 100.0 * st.measured.creep_strain,
                    100.0 * st.instantaneous_error, 100.0 * st.creep_error, 100.0 * st.measured.curve_error);
        std::fflush(stdout);
        log.push_back({{"iteration", st.iteration},
                       {"run", st.run},
                       {"role", st.iteration > 0 ? "iteration" : "jacobian"},
                       {"modulus_factor", st.modulus_factor},
                       {"viscosity_factor", st.viscosity_factor},
                       {"instantaneous_strain", st.measured.instantaneous_strain},
                       {"creep_strain", st.measured.creep_strain},
                       {"instantaneous_error", st.instantaneous_error},
                       {"creep_error", st.creep_error},
                       {"curve_are", st.measured.curve_error},
                       {"dem", parameters_json(map_bbm_to_dem(t.fit, phi, st.modulus_factor, st.viscosity_factor),
                                               creep_calibration_scenario(base, map_bbm_to_dem(t.fit, phi, st.modulus_factor,
                                                                                               st.viscosity_factor)))},
                       {"dir", fmt::format("run_{}", st.run)}});
    };
    const CreepCalibrationResult result = calibrate_creep_secant(t, runs, report);
    const CreepStep& best = result.best();
    const DemCreepParameters dem = map_bbm_to_dem(t.fit, phi, best.modulus_factor, best.viscosity_factor);
    nlohmann::json doc = {
        {"scenario", o.scenario.string()},
        {"fit", o.fit.string()},
        {"fitted_bbm", {{"E1", t.fit.burgers.kelvin_modulus}, {"eta1", t.fit.burgers.kelvin_viscosity},
                        {"E2", t.fit.burgers.maxwell_modulus}, {"eta2", t.fit.burgers.maxwell_viscosity},
                        {"E3", t.fit.bond_modulus}}},
        {"stage", {{"stress_Pa", t.stress}, {"duration_s", t.duration}, {"time_scale", protocol.time_scale}}},
        {"creep_share_phi", phi},
        {"target", {{"instantaneous_strain", result.target.instantaneous_strain},
                    {"creep_strain", result.target.creep_strain}}},
        {"tolerance", t.tolerance},
        {"max_iterations", t.max_iterations},
        {"method", "Broyden secant on (ln a, ln v) -> (ln instantaneous strain, ln creep strain) of the first stage; "
                   "a scales all moduli and viscosities, v the viscosities; mapping E_bar* = a E3/(1-phi), "
                   "E_K = a E1/phi, E_M = a E2/phi, eta = a v eta_fit/phi (docs/calibration.md section 9.2)"},
        {"initial_jacobian", {{"kind", t.jacobian == InitialJacobian::Analytic ? "analytic" : "runs"},
                              {"B0", {{result.jacobian[0][0], result.jacobian[0][1]},
                                      {result.jacobian[1][0], result.jacobian[1][1]}}}}},
        {"converged", result.converged},
        {"runs", log},
        {"best_run", best.run},
        {"calibrated_parameters", parameters_json(dem, creep_calibration_scenario(base, dem))},
    };
    std::printf("  %s after %zu run(s); best run %d: modulus x %.5f, viscosity x %.5f\n",
                result.converged ? "converged" : "NOT converged", result.steps.size(), best.run, best.modulus_factor,
                best.viscosity_factor);
    if (!root) return result.converged ? kExitOk : kExitSimulationFailure;  // rank 0 writes the report
    bool verification_ran = true;
    if (o.lab && o.verify) {
        VerificationOptions vo;
        vo.run_dir = o.out / "verify";
        vo.compare_dir = o.out;
        vo.fit_file = o.fit;
        vo.threads = o.threads * t.jobs;  // one run: the cores the side-by-side runs had (bit-identical for any count)
        vo.match_tolerance = o.match_tolerance;
        Scenario calibrated = creep_calibration_scenario(base, dem);
        calibrated.name = base.name;
        bool all_match = false;
        doc["verification"] = run_verification(calibrated, *o.lab, vo, all_match);
        verification_ran = !doc["verification"].contains("run_error");
    } else if (o.lab) {
        doc["lab_comparison"] = compare_best_run(o.out / fmt::format("run_{}", best.run) / "history.csv", *o.lab, o.fit, o.out);
    }
    write_json_atomically(o.out / "calibration.json", doc);
    std::printf("  calibrated parameters: %s\n  wrote %s\n", doc["calibrated_parameters"].dump().c_str(),
                (o.out / "calibration.json").string().c_str());
    return result.converged && verification_ran ? kExitOk : kExitSimulationFailure;
}

}  // namespace creepdem::calibrate
