#include "protocols/creep_report.hpp"

#include <cstdio>

#include <fmt/format.h>

namespace creepdem {

std::vector<std::string> CreepHistory::columns(const std::vector<std::string>& solver_columns) {
    std::vector<std::string> c = {"physical_time", "stage", "target_stress", "axial_strain", "axial_stress",
                                  "lateral_strain", "stress_error"};
    c.insert(c.end(), solver_columns.begin(), solver_columns.end());
    c.insert(c.end(), {"cracks_tension", "cracks_shear", "cracks"});
    return c;
}

std::string_view stop_reason_text(CreepStop stop) {
    switch (stop) {
        case CreepStop::AllStagesDone: return "all stages done";
        case CreepStop::MaxSteps: return "max_steps";
        case CreepStop::Failure: return "creep failure";
    }
    return "creep failure";
}

StageAnalysis analyse_creep_stage(const HistoryTable& history, const CreepStageRecord& st, std::size_t window,
                                  bool load_step_overshoots) {
    const std::size_t a = st.first_row, n = st.last_row - st.first_row + 1;
    StageAnalysisOptions options;
    options.window = window;
    options.load_step_overshoots = load_step_overshoots;
    return analyse_stage(history.column("physical_time").subspan(a, n), history.column("axial_strain").subspan(a, n),
                         st.held_row - a, options);
}

nlohmann::json creep_stage_json(const HistoryTable& history, const CreepStageRecord& st, const StageAnalysis& an) {
    const auto t = history.column("physical_time");
    const std::size_t settled = st.first_row + an.settled_index;
    return {{"stage", st.index},
            {"stress_Pa", st.stress},
            {"duration_s", st.duration},
            {"start_time_s", st.start_time},
            {"strain_at_end", history.column("axial_strain")[st.last_row]},
            {"instantaneous_strain", an.instantaneous_strain},
            // physical time from the first sample at the target stress to where the load step settled
            {"settle_time_s", settled < t.size() ? t[settled] - t[st.held_row] : 0.0},
            {"creep_strain", an.creep_strain},
            {"min_strain_rate_per_s", an.min_strain_rate},
            {"cracks_formed", st.cracks_after - st.cracks_before},
            {"phases", an.phases.describe()}};
}

void add_measured_strength(nlohmann::json& results, const CreepProtocolDef& p) {
    if (!(p.measured_strength > 0.0)) return;
    if (p.given_strength > 0.0) results["strength"] = {{"ucs_Pa", p.measured_strength}, {"given", true}};
    else results["strength"] = {{"ucs_Pa", p.measured_strength}, {"strain_rate_per_s", p.strength_strain_rate}, {"dir", "strength"}};
    auto& stages = results["stages"];
    for (std::size_t k = 0; k < stages.size() && k < p.stress_ratios.size(); ++k) stages[k]["stress_ratio"] = p.stress_ratios[k];
}

void add_creep_outcome(nlohmann::json& results, const CreepOutcome& outcome, const std::vector<CreepStageRecord>& stages) {
    const bool failed = outcome.stop == CreepStop::Failure;
    results["failed"] = failed;
    results["stop_reason"] = stop_reason_text(outcome.stop);
    if (failed) {
        const CreepFailure& f = *outcome.failure;
        results["failure"] = {{"reason", f.reason}, {"stage", f.stage}, {"physical_time_s", f.time},
                              {"physical_time_h", f.time / 3600.0}};
        for (const CreepStageRecord& st : stages)
            if (static_cast<int>(st.index) == f.stage) results["failure"]["time_in_stage_s"] = f.time - st.start_time;
    }
}

void write_stage_pictures(World& world, const RecorderOptions& options, const std::string& name,
                          const CreepStageRecord& st, bool failed_here, double time, const PictureReference& reference) {
    if (!options.pictures) return;
    write_world_pictures(world, options.dir / "pictures", failed_here ? "failure" : fmt::format("stage{}_end", st.index),
                         fmt::format("{}: {} of stage {} ({:g} MPa), {:.3g} h, {} cracks", name, failed_here ? "failure" : "end",
                                     st.index, st.stress / 1e6, time / 3600.0, world.crack_counts().total()),
                         &reference);
}

void write_creep_plot(const HistoryTable& history, const std::vector<CreepStageRecord>& stages, const std::string& title,
                      const std::filesystem::path& dir, std::size_t window, bool load_step_overshoots) {
    std::vector<StageMarker> markers;
    std::vector<StageCreep> creep;
    for (const auto& st : stages) {
        markers.push_back({st.start_time, st.stress});
        const StageAnalysis an = analyse_creep_stage(history, st, window, load_step_overshoots);
        creep.push_back({st.stress, st.first_row, st.first_row + an.settled_index, st.last_row});
    }
    write_strain_time_png(history, markers, title, dir / "strain_time.png");
    write_creep_view_pngs(history, creep, window, title, dir / "creep_strain.png", dir / "creep_rate.png");
}

void print_creep_failure(const std::string& name, const CreepFailure& f, int digits) {
    std::fprintf(stderr, "%s\n",
                 fmt::format("{}: CREEP FAILURE in stage {} at {:.{}g} h: {}", name, f.stage, f.time / 3600.0, digits, f.reason)
                     .c_str());
}

}  // namespace creepdem
