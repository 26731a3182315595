#include "protocols/creep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>
#include <vector>

#include <fmt/format.h>

#include "analysis/run_crack_pattern.hpp"
#include "core/error.hpp"
#include "protocols/creep_report.hpp"
#include "protocols/rock_setup.hpp"
#include "protocols/stages/consolidate.hpp"
#include "protocols/stages/relax.hpp"
#include "protocols/stages/stress_hold.hpp"
#include "record/world_pictures.hpp"

namespace creepdem {

namespace {

// The explicit (time-scaled) multi-stage creep test: set-up, relaxation, then each stage a stress hold
// under the servo (stages/stress_hold.hpp), then the report.
class ExplicitCreepTest {
public:
    ExplicitCreepTest(const Scenario& sc, const Specimen& sp, const RecorderOptions& options)
        : sc_(sc),
          p_(std::get<CreepProtocolDef>(sc.protocol)),
          options_(options),
          k_(p_.time_scale),
          rock_(make_rock_world(sc, sp, k_, p_.confining_stress > 0.0)),
          world_(rock_.world),
          test_(rock_, sc, options, CreepHistory::columns({"strain_rate"}), {sc.output.history_every, 0, k_, sc.output.vtk_frames}) {}

    int run() {
        // What the composition keeps beside the stages, for a resumed run (stages/lab_test.hpp).
        test_.keep(ref_x_);
        test_.keep(ref_y_);
        try {
            test_.sample();
            test_.snapshot();
            relax_steps_ = relax(test_, {p_.relax_ratio, p_.relax_max_steps}).steps;
            ref_x_ = world_.particles().x;
            ref_y_ = world_.particles().y;
            if (test_.pictures()) write_world_pictures(world_, options_.dir / "pictures", "initial", sc_.name + ": initial");
            if (p_.confining_stress > 0.0) consolidation_steps_ = consolidate(test_, {p_.confining_stress}).steps;
            test_.sample();
            double total = 0.0, done = 0.0;
            for (const auto& s : p_.stages) total += s.duration;
            for (const CreepStageDef& s : p_.stages) {
                test_.set_progress_span(done / total, s.duration / total);
                done += s.duration;
                const StressHoldResult r = stress_hold(test_, {s.stress, s.duration, {p_.servo_relaxation, p_.servo_max_velocity},
                                                              p_.hold_tolerance, p_.failure_strain, p_.failure_rate_factor,
                                                              p_.rate_window, p_.max_steps});
                stages_.push_back(r.record);
                if (r.stop == HoldStop::StepLimit) outcome_.stop = CreepStop::MaxSteps;
                if (r.failure) outcome_.fail(*r.failure);
                test_.snapshot();
                if (!test_.replaying())
                    write_stage_pictures(world_, options_, sc_.name, r.record, outcome_.stop == CreepStop::Failure,
                                         test_.physical_time(), PictureReference{ref_x_, ref_y_});
                if (!outcome_.running()) break;
            }
        } catch (const SimulationError& e) {
            test_.recorder().finish(world_, "failed", {{"protocol", "creep"}}, e.what());
            throw;
        }
        report();
        return kExitOk;
    }

private:
    // Per-stage analysis (physical time), summary.json, the strain-time plot and the closing lines.
    void report() {
        const HistoryTable& h = test_.history();
        nlohmann::json stage_json = nlohmann::json::array();
        for (const CreepStageRecord& st : stages_) {
            StageAnalysis an = analyse_creep_stage(h, st, p_.rate_window, true);
            // The stage the run stopped in by creep failure (a sustained strain-rate runaway or the failure
            // strain, tested during the run over > 3 rate windows) is in the accelerated phase, whatever the
            // end of the windowed rate, which the stop truncates, shows.
            const auto& f = outcome_.failure;
            if (f && f->by_creep() && f->stage == static_cast<int>(st.index)) an.phases.accelerated = true;
            nlohmann::json j = creep_stage_json(h, st, an);
            j["held"] = st.held;
            j["final_strain_rate_per_s"] = an.final_strain_rate;
            stage_json.push_back(j);
        }
        const auto counts = world_.crack_counts();
        nlohmann::json results = {{"protocol", "creep"},
                                  {"time_scale", k_},
                                  {"time_scale_meaning", "physical seconds per simulated second; viscosities divided by it"},
                                  {"bonds_installed", rock_.bonds},
                                  {"creep_contacts", rock_.creep_contacts},
                                  {"creep_group_grains", rock_.group2_grains},
                                  {"relaxation_steps", relax_steps_},
                                  {"stages", stage_json}};
        add_crack_counts(results, counts);
        if (p_.confining_stress > 0.0) {
            results["confining_stress_Pa"] = p_.confining_stress;
            results["consolidation_steps"] = consolidation_steps_;
        }
        add_creep_outcome(results, outcome_, stages_);
        add_measured_strength(results, p_);
        // Clusters, orientations, wing cracks (docs/crack-pattern.md); no uniaxial stages in a creep test.
        results["crack_pattern"] =
            analysis::analyse_run_cracks(world_, sc_.flaws, h, 0, false, options_.dir, sc_.name + ": crack orientations");
        test_.recorder().finish(world_, "completed", results);
        write_creep_plot(h, stages_, fmt::format("{}: multi-stage creep (time scale k = {:.3g})", sc_.name, k_), options_.dir,
                         p_.rate_window, true);

        for (const auto& s : stage_json) {
            std::fprintf(stderr, "  stage %d  %5.1f MPa: instantaneous %.4g%%, creep %.4g%%, min rate %.3g 1/s, cracks %d, %s\n",
                         s["stage"].get<int>(), s["stress_Pa"].get<double>() / 1e6, 100 * s["instantaneous_strain"].get<double>(),
                         100 * s["creep_strain"].get<double>(), s["min_strain_rate_per_s"].get<double>(),
                         s["cracks_formed"].get<int>(), s["phases"].get<std::string>().c_str());
        }
        if (outcome_.failure) print_creep_failure(sc_.name, *outcome_.failure, 3);
        std::fprintf(stderr, "%s: results in %s\n", sc_.name.c_str(), options_.dir.string().c_str());
    }

    const Scenario& sc_;
    const CreepProtocolDef& p_;
    const RecorderOptions& options_;
    const double k_;
    RockWorld rock_;
    World& world_;
    LabTest test_;
    std::uint64_t relax_steps_ = 0, consolidation_steps_ = 0;
    std::vector<double> ref_x_, ref_y_;
    std::vector<CreepStageRecord> stages_;
    CreepOutcome outcome_;
};

}  // namespace

int run_creep(const Scenario& sc, const Specimen& sp, const RecorderOptions& options) {
    if (std::get<CreepProtocolDef>(sc.protocol).solver == "implicit") return run_creep_implicit(sc, sp, options);
    return ExplicitCreepTest(sc, sp, options).run();
}

}  // namespace creepdem
