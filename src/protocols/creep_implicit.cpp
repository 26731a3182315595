// Multi-stage creep in physical time ([protocol] solver = "implicit"): relaxation, then one
// physical-time hold per stage (stages/physical_time_creep.hpp documents the solver:
// docs/creep-physical-time.md, docs/theory/physical-time-creep.md §7), then the report with the
// solver's cost against the explicit time-scaled estimate.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/creep_displacement.hpp"
#include "core/error.hpp"
#include "io/duration_text.hpp"
#include "protocols/creep.hpp"
#include "protocols/creep_report.hpp"
#include "protocols/rock_setup.hpp"
#include "protocols/stages/consolidate.hpp"
#include "protocols/stages/lab_test.hpp"
#include "protocols/stages/physical_time_creep.hpp"
#include "protocols/stages/relax.hpp"
#include "record/world_pictures.hpp"

namespace creepdem {

namespace {

PhysicalTimeSettings solver_settings(const CreepProtocolDef& p) {
    return {p.rate_tolerance,    p.equilibrium_tolerance, p.event_time_tolerance, p.max_step_fraction,
            p.min_step_factor,   p.max_relaxation_cycles, p.max_cascade_cycles,   p.failure_strain,
            p.max_load_solves};
}

// The physical-time multi-stage creep test: relaxation, the solver's set-up and quasi-static check,
// then one physical-time hold per stage (stages/physical_time_creep.hpp), then the report.
class PhysicalTimeCreepTest {
public:
    PhysicalTimeCreepTest(const Scenario& sc, const Specimen& sp, const RecorderOptions& options)
        : sc_(sc),
          p_(std::get<CreepProtocolDef>(sc.protocol)),
          options_(options),
          rock_(make_rock_world(sc, sp, 1.0, p_.confining_stress > 0.0)),
          world_(rock_.world),
          test_(rock_, sc, options, CreepHistory::columns({"step_h", "rejected_steps", "relaxation_cycles"}),
                {sc.output.history_every, 0, 1.0, sc.output.vtk_frames}) {
        CREEPDEM_ASSERT(p_.time_scale == 1.0);  // the scenario reader refuses time_scale with the implicit solver
        for (const auto& s : p_.stages) total_duration_ += s.duration;
    }

    int run() {
        // What the composition keeps beside the stages, for a resumed run (stages/lab_test.hpp).
        test_.keep(ref_x_);
        test_.keep(ref_y_);
        try {
            test_.sample();
            test_.snapshot();
            relax_steps_ = relax(test_, {p_.relax_ratio, p_.relax_max_steps}).steps;
            if (p_.confining_stress > 0.0) consolidation_steps_ = consolidate(test_, {p_.confining_stress}).steps;
            world_.set_time(0.0);
            ref_x_ = world_.particles().x;
            ref_y_ = world_.particles().y;
            if (test_.pictures()) write_world_pictures(world_, options_.dir / "pictures", "initial", sc_.name + ": initial");
            creep_.emplace(test_, solver_settings(p_));
            test_.keep(*creep_);
            test_.sample();
            double done = 0.0;
            for (const CreepStageDef& s : p_.stages) {
                test_.set_progress_span(done / total_duration_, s.duration / total_duration_);
                done += s.duration;
                stages_.push_back(creep_->hold(s.stress, s.duration));
                const PhysicalTimeHoldResult& st = stages_.back();
                if (st.failure) outcome_.fail(*st.failure);
                test_.snapshot();
                if (!test_.replaying()) {
                    write_stage_pictures(world_, options_, sc_.name, st.record, !outcome_.running(), creep_->time(),
                                         PictureReference{ref_x_, ref_y_});
                    if (test_.pictures() && !st.failure) write_creep_displacement(st);
                }
                if (!outcome_.running()) break;
            }
        } catch (const SimulationError& e) {
            test_.recorder().finish(world_, "failed", {{"protocol", "creep"}, {"solver", "implicit"}}, e.what());
            throw;
        }
        report();
        return kExitOk;
    }

private:
    // The grains' displacement in the hold, from the end of its load change (the paper's Fig. 7b).
    void write_creep_displacement(const PhysicalTimeHoldResult& st) {
        const ParticleStore& p = world_.particles();
        if (st.loaded.x.size() != p.size()) return;
        analysis::DisplacementField f{p.x, p.y, p.radius, p.x, p.y};
        for (std::size_t i = 0; i < p.size(); ++i) {
            f.ux[i] -= st.loaded.x[i];
            f.uy[i] -= st.loaded.y[i];
        }
        analysis::write_creep_displacement(f, options_.dir, static_cast<int>(st.record.index),
                                           fmt::format("{}: creep displacement in stage {} ({:g} MPa, {})", sc_.name,
                                                       st.record.index, st.record.stress / 1e6,
                                                       format_physical_duration(st.record.duration)));
    }

    // Per-stage analysis, the cost figures, summary.json, the plot and the closing lines.
    void report() {
        const HistoryTable& hist = test_.history();
        nlohmann::json stage_json = nlohmann::json::array();
        std::vector<CreepStageRecord> records;
        for (const PhysicalTimeHoldResult& st : stages_) {
            nlohmann::json j = creep_stage_json(hist, st.record, analyse_creep_stage(hist, st.record, 2, false));
            j["creep_steps"] = st.steps;
            j["rejected_steps"] = st.rejected;
            j["events"] = st.events;
            j["event_location_solves"] = st.location_solves;
            j["load_events"] = st.load_events;
            j["load_location_solves"] = st.load_location_solves;
            j["load_cycles"] = st.load_cycles;
            j["step_cycles"] = st.cycles;
            j["cascade_cycles"] = st.cascade_cycles;
            j["cycles_per_step"] = st.steps ? static_cast<double>(st.cycles) / static_cast<double>(st.steps) : 0.0;
            stage_json.push_back(j);
            records.push_back(st.record);
        }
        // The explicit time-scaled run this replaces: viscosities divided by k so that the separation
        // S = tau_min/(k t_wave) is the paper's ~40 (docs/theory/time-scale.md) costs total_duration/(k dt) cycles.
        const double separation = 40.0;
        const double k_explicit = creep_->shortest_viscous_time() / (separation * creep_->wave_transit_time());
        // Without viscous contacts (a pure parallel-bond twin) there is no time scale to compare with: NaN
        // (null in the summary), not a cost of 0.
        const double explicit_cycles = std::isfinite(k_explicit) && k_explicit > 0.0
                                           ? total_duration_ / (k_explicit * creep_->explicit_timestep())
                                           : std::numeric_limits<double>::quiet_NaN();
        const std::uint64_t total_cycles = creep_->total_cycles();
        const auto counts = world_.crack_counts();
        nlohmann::json results = {{"protocol", "creep"},
                                  {"solver", "implicit"},
                                  {"bonds_installed", rock_.bonds},
                                  {"creep_contacts", rock_.creep_contacts},
                                  {"relaxation_steps", relax_steps_},
                                  {"shortest_viscous_time_s", creep_->shortest_viscous_time()},
                                  {"wave_transit_time_s", creep_->wave_transit_time()},
                                  {"total_cycles", total_cycles},
                                  {"rejected_steps", creep_->rejected_steps()},
                                  {"explicit_cycles_estimate", explicit_cycles},
                                  {"explicit_estimate_meaning",
                                   "time-scaled explicit run at separation tau_min/(k t_wave) = 40, the paper's"},
                                  {"speed_up_vs_explicit_estimate",
                                   total_cycles > 0 ? explicit_cycles / static_cast<double>(total_cycles)
                                                    : std::numeric_limits<double>::quiet_NaN()},
                                  {"real_time_explicit_cycles", total_duration_ / creep_->explicit_timestep()},
                                  {"stages", stage_json},
                                  {"events", creep_->events()}};
        add_crack_counts(results, counts);
        if (p_.confining_stress > 0.0) {
            results["confining_stress_Pa"] = p_.confining_stress;
            results["consolidation_steps"] = consolidation_steps_;
        }
        add_creep_outcome(results, outcome_, records);
        add_measured_strength(results, p_);
        test_.recorder().finish(world_, "completed", results);
        write_creep_plot(hist, records, fmt::format("{}: multi-stage creep in physical time (implicit)", sc_.name), options_.dir,
                         2, false);

        for (const auto& s : stage_json) {
            std::fprintf(stderr, "  stage %d  %5.1f MPa: instantaneous %.4g%%, creep %.4g%%, cracks %d, %llu steps (%llu rejected), %llu cycles\n",
                         s["stage"].get<int>(), s["stress_Pa"].get<double>() / 1e6, 100 * s["instantaneous_strain"].get<double>(),
                         100 * s["creep_strain"].get<double>(), s["cracks_formed"].get<int>(),
                         static_cast<unsigned long long>(s["creep_steps"].get<std::uint64_t>()),
                         static_cast<unsigned long long>(s["rejected_steps"].get<std::uint64_t>()),
                         static_cast<unsigned long long>(s["load_cycles"].get<std::uint64_t>() + s["step_cycles"].get<std::uint64_t>() +
                                                         s["cascade_cycles"].get<std::uint64_t>()));
        }
        const double wall = test_.recorder().elapsed_seconds();
        const std::string estimate =
            std::isfinite(explicit_cycles)
                ? fmt::format("explicit time-scaled estimate {:.3g} (speed-up {:.3g})", explicit_cycles,
                              total_cycles ? explicit_cycles / static_cast<double>(total_cycles) : 0.0)
                : std::string("no viscous contacts, so no explicit time-scaled estimate");
        std::fprintf(stderr, "%s: %llu cycles in all; %s; wall-clock time %d min %02d s\n", sc_.name.c_str(),
                     static_cast<unsigned long long>(total_cycles), estimate.c_str(), static_cast<int>(wall / 60.0),
                     static_cast<int>(wall) % 60);
        if (outcome_.failure) print_creep_failure(sc_.name, *outcome_.failure, 4);
        std::fprintf(stderr, "%s: results in %s\n", sc_.name.c_str(), options_.dir.string().c_str());
    }

    const Scenario& sc_;
    const CreepProtocolDef& p_;
    const RecorderOptions& options_;
    RockWorld rock_;
    World& world_;
    LabTest test_;
    std::optional<PhysicalTimeCreep> creep_;
    double total_duration_ = 0.0;
    std::uint64_t relax_steps_ = 0, consolidation_steps_ = 0;
    std::vector<double> ref_x_, ref_y_;
    std::vector<PhysicalTimeHoldResult> stages_;
    CreepOutcome outcome_;
};

}  // namespace

int run_creep_implicit(const Scenario& sc, const Specimen& sp, const RecorderOptions& options) {
    return PhysicalTimeCreepTest(sc, sp, options).run();
}

}  // namespace creepdem
