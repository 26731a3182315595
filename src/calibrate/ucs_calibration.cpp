#include "calibrate/ucs_calibration.hpp"

#include <cstdio>
#include <variant>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/json_summary.hpp"
#include "io/text_file.hpp"
#include "run/run_scenario.hpp"

namespace creepdem::calibrate {

namespace {

// Scales the moduli of a spec by `a` (ScalesModuli) and its bond strengths by `b` (ScalesStrengths).
// Returns whether the model has strengths; a model that cannot be scaled is refused, never skipped.
bool scale_spec(ModelSpec& spec, double a, double b) {
    return std::visit([&](auto& params) {
        using M = std::tuple_element_t<model_index_of_params<ModelList, std::decay_t<decltype(params)>>(), ModelList>;
        if constexpr (!ScalesModuli<M>) {
            throw InputError(fmt::format("creepdem calibrate cannot scale the stiffness of the contact model '{}'", M::name));
            return false;
        } else {
            M::scale_moduli(params, a);
            if constexpr (ScalesStrengths<M>) M::scale_strengths(params, b);
            return ScalesStrengths<M>;
        }
    }, spec);
}

double summary_number(const nlohmann::json& summary, const char* key, const std::filesystem::path& file) {
    if (!summary.contains("results") || !summary["results"].contains(key) || !summary["results"][key].is_number()) {
        throw SimulationError(fmt::format("{}: no number results.{}; the UCS run did not finish", file.string(), key));
    }
    return summary["results"][key].get<double>();
}

}  // namespace

Scenario scaled_scenario(const Scenario& base, double a, double b) {
    if (!std::holds_alternative<UniaxialProtocolDef>(base.protocol)) {
        throw InputError(fmt::format("{}: creepdem calibrate needs a [protocol] kind = \"uniaxial\" scenario", base.file));
    }
    if (!base.bonding) throw InputError(fmt::format("{}: creepdem calibrate needs a [contacts.bond] parallel bond", base.file));
    Scenario s = base;
    scale_spec(s.ball_ball, a, b);
    scale_spec(s.ball_wall, a, b);
    if (!scale_spec(s.bonding->bond, a, b)) {
        throw InputError(fmt::format("{}: [contacts.bond] must be a bonded model with strengths (parallel_bond) for creepdem calibrate", base.file));
    }
    return s;
}

nlohmann::json scaled_parameters_json(const Scenario& s) {
    const auto& pb = std::get<ParallelBondModel::Params>(s.bonding->bond);
    nlohmann::json j = {
        {"bond", {{"effective_modulus", pb.linear.effective_modulus},
                  {"bond_effective_modulus", pb.bond_effective_modulus},
                  {"tensile_strength", pb.tensile_strength},
                  {"cohesion", pb.cohesion}}},
    };
    if (const auto* lin = std::get_if<LinearModel::Params>(&s.ball_ball)) {
        j["ball_ball"] = {{"effective_modulus", lin->effective_modulus}};
    }
    if (const auto* lin = std::get_if<LinearModel::Params>(&s.ball_wall)) {
        j["ball_wall"] = {{"effective_modulus", lin->effective_modulus}};
    }
    return j;
}

int run_ucs_calibration(const UcsCalibrationOptions& o) {
    validate(o.targets);
    const Scenario base = read_scenario(o.scenario);
    (void)scaled_scenario(base, 1.0, 1.0);  // checks the scenario before any run
    prepare_output_directory(o.out);
    std::printf("creepdem calibrate: %s, targets E50 %.4g GPa, UCS %.4g MPa, tolerance %.3g %%\n",
                o.scenario.string().c_str(), o.targets.young_modulus / 1e9, o.targets.ucs / 1e6,
                100.0 * o.targets.tolerance);
    std::printf("  run  modulus x  strength x   E50 [GPa]  UCS [MPa]   E error  UCS error\n");
    std::fflush(stdout);

    nlohmann::json runs = nlohmann::json::array();
    const MacroRun run = [&](double a, double b, int k) {
        RunOverrides ov;
        ov.out_dir = o.out / fmt::format("run_{}", k);
        ov.threads = o.threads;
        ov.progress = false;
        ov.pictures = false;
        Scenario s = scaled_scenario(base, a, b);
        s.name = fmt::format("{}_calibration_{}", base.name, k);
        const int rc = run_scenario(s, ov);
        if (rc != 0) throw SimulationError(fmt::format("calibration run {} exited with code {}", k, rc));
        const auto summary_file = *ov.out_dir / "summary.json";
        const auto summary = nlohmann::json::parse(read_text_file(summary_file));
        return MacroProperties{summary_number(summary, "young_modulus_Pa", summary_file),
                               summary_number(summary, "ucs_Pa", summary_file)};
    };
    const StepReport report = [&](const CalibrationStep& st) {
        std::printf("  %3d  %9.5f  %10.5f  %10.4g  %9.4g  %+7.2f %%  %+7.2f %%\n", st.run, st.modulus_factor,
                    st.strength_factor, st.measured.young_modulus / 1e9, st.measured.ucs / 1e6,
                    100.0 * st.young_modulus_error, 100.0 * st.ucs_error);
        std::fflush(stdout);
        runs.push_back({{"run", st.run},
                        {"modulus_factor", st.modulus_factor},
                        {"strength_factor", st.strength_factor},
                        {"young_modulus_Pa", st.measured.young_modulus},
                        {"ucs_Pa", st.measured.ucs},
                        {"young_modulus_error", st.young_modulus_error},
                        {"ucs_error", st.ucs_error},
                        {"dir", fmt::format("run_{}", st.run)}});
    };
    const CalibrationResult result = calibrate_secant(o.targets, run, report);
    const CalibrationStep& best = result.best();
    const Scenario calibrated = scaled_scenario(base, best.modulus_factor, best.strength_factor);
    const nlohmann::json doc = {
        {"scenario", o.scenario.string()},
        {"targets", {{"young_modulus_Pa", o.targets.young_modulus}, {"ucs_Pa", o.targets.ucs},
                     {"tolerance", o.targets.tolerance}, {"max_runs", o.targets.max_runs}}},
        {"method", "Broyden secant on (ln modulus factor, ln strength factor) -> (ln E50, ln UCS), B0 = identity, "
                   "steps capped at ln 4 (docs/calibration.md section 9)"},
        {"converged", result.converged},
        {"runs", runs},
        {"best_run", best.run},
        {"calibrated_parameters", scaled_parameters_json(calibrated)},
    };
    write_json_atomically(o.out / "calibration.json", doc);
    std::printf("  %s after %zu run(s); best run %d: moduli x %.5f, strengths x %.5f\n",
                result.converged ? "converged" : "NOT converged", result.steps.size(), best.run, best.modulus_factor,
                best.strength_factor);
    std::printf("  calibrated parameters: %s\n  wrote %s\n", scaled_parameters_json(calibrated).dump().c_str(),
                (o.out / "calibration.json").string().c_str());
    return result.converged ? kExitOk : kExitSimulationFailure;
}

}  // namespace creepdem::calibrate
