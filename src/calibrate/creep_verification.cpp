#include "calibrate/creep_verification.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <variant>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/json_summary.hpp"
#include "io/text_file.hpp"
#include "lab/compare_report.hpp"
#include "lab/curve_compare.hpp"
#include "run/run_scenario.hpp"

namespace creepdem::calibrate {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kLastStageMargin = 1e-6;  ///< relative; 0.09 s of a 24 h stage

std::string percent(double fraction) { return std::isfinite(fraction) ? fmt::format("{:.3g} %", 100.0 * fraction) : "n/a"; }

// The fit's own average relative errors from fit.json (`creepdem fit`): overall, and per stage when
// the fit's stage k has the stress of the laboratory stage k (the same file, staged the same way).
struct FitErrors {
    double overall = kNaN;
    std::vector<double> stages;  ///< [-], indexed by stage - 1; NaN where unknown
};

FitErrors read_fit_errors(const std::filesystem::path& fit_file, const lab::StagedCurve& lab) {
    FitErrors f;
    f.stages.assign(lab.stages.size(), kNaN);
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(read_text_file(fit_file));
    } catch (const nlohmann::json::parse_error&) {
        return f;  // read_bbm_fit_file has already accepted the file; no errors in it is "unknown"
    }
    const auto fraction = [](const nlohmann::json& o) {
        const auto it = o.find("average_relative_error_percent");
        return it != o.end() && it->is_number() ? it->get<double>() / 100.0 : kNaN;
    };
    f.overall = fraction(j);
    const auto stages = j.find("stages");
    if (stages == j.end() || !stages->is_array()) return f;
    for (const auto& s : *stages) {
        if (!s.is_object() || !s.contains("stage") || !s["stage"].is_number_integer() || !s.contains("stress_Pa") ||
            !s["stress_Pa"].is_number()) {
            continue;
        }
        const int k = s["stage"].get<int>();
        if (k < 1 || k > static_cast<int>(lab.stages.size())) continue;
        const double stress = lab.stages[static_cast<std::size_t>(k - 1)].stress;
        if (std::abs(s["stress_Pa"].get<double>() - stress) <= 0.01 * std::abs(stress)) {
            f.stages[static_cast<std::size_t>(k - 1)] = fraction(s);
        }
    }
    return f;
}

}  // namespace

std::vector<CreepStageDef> lab_creep_stages(const lab::StagedCurve& lab) {
    std::vector<CreepStageDef> out;
    const auto& st = lab.stages;
    for (std::size_t k = 0; k < st.size(); ++k) {
        const lab::LabStage& s = st[k];
        double duration = 0.0;
        if (k + 1 < st.size()) {
            duration = st[k + 1].start_time - s.start_time;
        } else {  // to its last row, and a hair beyond so that rounding cannot leave that row outside
            duration = (s.end_time - s.start_time) * (1.0 + kLastStageMargin);
        }
        if (!(s.stress > 0.0)) {
            throw InputError(fmt::format("{}: stage {} (lines {}-{}) has stress {:.4g} MPa; the DEM verification run "
                                         "holds compressive stresses > 0 only (use --no-verify to skip it)",
                                         lab.curve.source, s.number, lab.curve.line_numbers[s.first_row],
                                         lab.curve.line_numbers[s.last_row], s.stress / 1e6));
        }
        if (!(duration > 0.0)) {
            throw InputError(fmt::format("{}: stage {} (lines {}-{}) has no duration: it needs at least two rows for the "
                                         "DEM verification run (use --no-verify to skip it)",
                                         lab.curve.source, s.number, lab.curve.line_numbers[s.first_row],
                                         lab.curve.line_numbers[s.last_row]));
        }
        out.push_back({s.stress, duration});
    }
    return out;
}

Scenario verification_scenario(Scenario calibrated, const lab::StagedCurve& lab) {
    auto* protocol = std::get_if<CreepProtocolDef>(&calibrated.protocol);
    if (protocol == nullptr) {
        throw InputError(fmt::format("{}: the verification run needs a kind = \"creep\" scenario", calibrated.file));
    }
    protocol->stages = lab_creep_stages(lab);  // the time scale and everything else stay
    return calibrated;
}

StageVerdict judge_stage(const StageCheck& c, double tolerance) {
    StageVerdict v;
    const bool covered = c.rows_compared == c.lab_rows && c.lab_rows > 0;
    v.matches = covered && !c.failed_here && c.held && std::isfinite(c.dem_are) && c.dem_are <= tolerance;
    if (v.matches) return v;
    if (c.rows_compared == 0) {
        v.reasons.push_back("the DEM run did not reach this stage");
        return v;
    }
    if (c.failed_here) v.reasons.push_back("the DEM specimen failed by creep in this stage");
    if (!c.held) v.reasons.push_back("the DEM servo never reached the stage's stress: the specimen cannot carry it");
    if (!covered && !c.failed_here) {
        v.reasons.push_back(fmt::format("only {} of its {} rows were simulated", c.rows_compared, c.lab_rows));
    }
    if (c.cracks > 0) v.reasons.push_back(fmt::format("{} bond(s) broke in the DEM stage", c.cracks));
    const std::string side = !std::isfinite(c.dem_bias) ? std::string("away from")
                             : c.dem_bias > 0.0         ? fmt::format("{} above", percent(c.dem_bias))
                                                        : fmt::format("{} below", percent(-c.dem_bias));
    if (std::isfinite(c.fit_are) && c.fit_are > tolerance) {
        v.reasons.push_back(fmt::format("the analytic BBM fit itself misses this stage by {}: the data are not "
                                        "linear BBM creep here",
                                        percent(c.fit_are)));
    } else if (c.stage == 1) {
        v.reasons.push_back(fmt::format("ARE {} > {} on the calibrated stage (DEM {} the data on average): see whether "
                                        "the iteration converged",
                                        percent(c.dem_are), percent(tolerance), side));
    } else if (c.held && !c.failed_here && std::isfinite(c.dem_are) && c.dem_are > tolerance) {
        v.reasons.push_back(fmt::format("a linear BBM cannot follow the DEM here: the fit follows the data ({}) but "
                                        "the DEM lies {} them on average",
                                        std::isfinite(c.fit_are) ? percent(c.fit_are) : std::string("fit error unknown"),
                                        side));
    }
    return v;
}

double stage_bias(const lab::StagedCurve& lab, const std::vector<double>& sim_at_lab, const lab::LabStage& stage) {
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t r = stage.first_row; r <= stage.last_row && r < sim_at_lab.size(); ++r) {
        const double e = lab.curve.strain[r];
        if (!std::isfinite(sim_at_lab[r]) || e == 0.0) continue;  // not compared, or no relative error (section 5)
        sum += (sim_at_lab[r] - e) / std::abs(e);
        ++n;
    }
    return n > 0 ? sum / static_cast<double>(n) : kNaN;
}

nlohmann::json run_verification(const Scenario& calibrated, const lab::StagedCurve& lab, const VerificationOptions& o,
                                bool& all_match) {
    all_match = false;
    if (!(o.match_tolerance > 0.0) || !std::isfinite(o.match_tolerance)) {
        throw InputError(fmt::format("--match-tolerance must be > 0, got {}", o.match_tolerance));
    }
    Scenario s = verification_scenario(calibrated, lab);
    s.name = calibrated.name + "_verification";
    const auto& protocol = std::get<CreepProtocolDef>(s.protocol);
    nlohmann::json stage_list = nlohmann::json::array();
    for (const CreepStageDef& st : protocol.stages) stage_list.push_back({{"stress_Pa", st.stress}, {"duration_s", st.duration}});
    nlohmann::json block = {{"run_dir", o.run_dir.filename().string()},
                            {"laboratory", lab.curve.source},
                            {"stages_run", stage_list},
                            {"time_scale", protocol.time_scale},
                            {"match_tolerance_percent", 100.0 * o.match_tolerance},
                            {"match_definition",
                             "a stage matches when the DEM-vs-laboratory average relative error of the stage is <= "
                             "match_tolerance_percent, all its laboratory rows were simulated and the DEM specimen did not "
                             "fail in it; the analytic fit's own error is given beside it (docs/calibration.md section 9.3)"}};
    std::printf("  verification: the best parameters over all %zu laboratory stages (time scale %.3g) -> %s\n",
                protocol.stages.size(), protocol.time_scale, o.run_dir.string().c_str());
    std::fflush(stdout);

    RunOverrides ov;
    ov.out_dir = o.run_dir;
    ov.threads = o.threads;
    ov.progress = false;
    ov.pictures = false;
    const auto t0 = std::chrono::steady_clock::now();
    try {
        const int rc = run_scenario(s, ov);
        if (rc != kExitOk) throw SimulationError(fmt::format("the verification run exited with code {}", rc));
    } catch (const SimulationError& e) {
        std::printf("  VERIFICATION RUN FAILED: %s\n", e.what());
        block["run_error"] = e.what();
        return block;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    block["run_time_s"] = seconds;

    // What the run itself says per stage: bonds broken, creep failure (protocols/creep.cpp summary).
    const auto summary = nlohmann::json::parse(read_text_file(o.run_dir / "summary.json"));
    const auto& results = summary.at("results");
    std::vector<int> cracks(lab.stages.size(), 0);
    std::vector<char> held(lab.stages.size(), 1);
    for (const auto& st : results.at("stages")) {
        const int k = st.at("stage").get<int>();
        if (k < 1 || k > static_cast<int>(cracks.size())) continue;
        cracks[static_cast<std::size_t>(k - 1)] = st.at("cracks_formed").get<int>();
        held[static_cast<std::size_t>(k - 1)] = st.at("held").get<bool>() ? 1 : 0;
        if (!st.at("held").get<bool>()) {
            std::printf("  THE DEM SPECIMEN DID NOT CARRY stage %d (%.4g MPa): the servo never reached the stress\n", k,
                        st.at("stress_Pa").get<double>() / 1e6);
        }
    }
    int failure_stage = 0;
    if (results.value("failed", false) && results.contains("failure")) {
        const auto& f = results["failure"];
        failure_stage = f.at("stage").get<int>();
        block["dem_failure"] = f;
        std::printf("  THE DEM SPECIMEN FAILED BY CREEP in stage %d at %.4g h: %s\n", failure_stage,
                    f.at("physical_time_h").get<double>(), f.at("reason").get<std::string>().c_str());
    } else {
        block["dem_failure"] = nullptr;
    }

    // The comparison: exactly `creepdem compare RUN/history.csv LAB.csv --out DIR` (--align stage1).
    const lab::SimCurve sim = lab::read_sim_history(o.run_dir / "history.csv");
    lab::CompareResult res;
    try {
        res = lab::compare_curves(sim, lab, lab::Alignment::FirstStage);
    } catch (const InputError& e) {
        std::printf("  no comparison: %s\n", e.what());
        block["run_error"] = fmt::format("no comparison: {}", e.what());
        return block;
    }
    std::fputs(lab::compare_table(sim, lab, res).c_str(), stdout);
    for (const auto& path : lab::write_compare_outputs(o.compare_dir, sim, lab, res)) {
        std::printf("  wrote %s\n", path.string().c_str());
    }

    const FitErrors fit = read_fit_errors(o.fit_file, lab);
    nlohmann::json stages = nlohmann::json::array();
    std::size_t matching = 0;
    std::printf("  stage   stress   DEM ARE (max)         DEM bias   fit ARE    verdict (match: DEM ARE <= %s)\n",
                percent(o.match_tolerance).c_str());
    for (const lab::LabStage& ls : lab.stages) {
        StageCheck c;
        c.stage = ls.number;
        c.stress = ls.stress;
        c.lab_rows = ls.rows();
        for (const lab::StageErrors& e : res.stages) {
            if (e.stage != ls.number) continue;
            c.rows_compared = e.stats.count;
            c.dem_are = e.stats.mean_relative;
            c.dem_max = e.stats.max_relative;
        }
        c.dem_bias = stage_bias(lab, res.sim_at_lab, ls);
        const auto i = static_cast<std::size_t>(ls.number - 1);
        c.fit_are = fit.stages[i];
        c.cracks = cracks[i];
        c.failed_here = failure_stage == ls.number;
        c.held = held[i] != 0;
        const StageVerdict v = judge_stage(c, o.match_tolerance);
        matching += v.matches ? 1 : 0;
        std::string why;
        for (const auto& r : v.reasons) why += (why.empty() ? "" : "; ") + r;
        std::printf("  %5d  %5.4g MPa  %8s (%8s)  %+8.3g %%  %9s    %s%s\n", c.stage, c.stress / 1e6,
                    percent(c.dem_are).c_str(), percent(c.dem_max).c_str(), 100.0 * c.dem_bias, percent(c.fit_are).c_str(),
                    v.matches ? "matches" : "DOES NOT MATCH: ", why.c_str());
        stages.push_back({{"stage", c.stage},
                          {"stress_Pa", c.stress},
                          {"lab_rows", c.lab_rows},
                          {"rows_compared", c.rows_compared},
                          {"dem_average_relative_error_percent", json_number(100.0 * c.dem_are)},
                          {"dem_max_relative_error_percent", json_number(100.0 * c.dem_max)},
                          {"dem_mean_signed_relative_error_percent", json_number(100.0 * c.dem_bias)},
                          {"fit_average_relative_error_percent", json_number(100.0 * c.fit_are)},
                          {"cracks_formed", c.cracks},
                          {"creep_failure", c.failed_here},
                          {"stress_held", c.held},
                          {"matches", v.matches},
                          {"reasons", v.reasons}});
    }
    all_match = matching == lab.stages.size();
    const double dem_are = res.overall.mean_relative;
    std::printf("  overall: DEM %s (max %s), analytic BBM fit %s; %zu of %zu stage(s) match within %s; run %.1f s\n",
                percent(dem_are).c_str(), percent(res.overall.max_relative).c_str(), percent(fit.overall).c_str(), matching,
                lab.stages.size(), percent(o.match_tolerance).c_str(), seconds);
    block["overall"] = {{"dem_average_relative_error_percent", json_number(100.0 * dem_are)},
                        {"dem_max_relative_error_percent", json_number(100.0 * res.overall.max_relative)},
                        {"fit_average_relative_error_percent", json_number(100.0 * fit.overall)},
                        {"rows_compared", res.rows.size()},
                        {"rows_outside_simulation", res.rows_outside}};
    block["stages"] = stages;
    block["stages_matching"] = matching;
    block["all_stages_match"] = all_match;
    block["files"] = {"compare.json", "compare.png"};
    return block;
}

}  // namespace creepdem::calibrate
