// Multi-stage creep in physical time ([protocol] solver = "implicit"; docs/creep-physical-time.md,
// docs/theory/physical-time-creep.md §7): creep steps h with the exact exponential update of every
// Burgers contact and a FIRE equilibrium solve between them, the clock frozen during load changes and
// cascades. Step control: h starts at h_min = min_step_factor x tau_min after each load change or
// event, grows by at most 2 per step under the viscous-rate indicator rho (target rate_tolerance) and
// is capped at max_step_fraction x the stage. A step in which a bond breaks is rejected and halved
// until it is shorter than event_time_tolerance x the stage (the failure located in time), then
// accepted and the cascade is solved with h = 0 (dashpots locked) until no bond breaks in a solve. A
// cascade that does not settle within max_cascade_cycles, or an equilibrium that cannot be found even
// at h_min, is creep failure, reported with the stage and the physical time.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "protocols/creep.hpp"
#include "protocols/creep_report.hpp"
#include "protocols/implicit_creep.hpp"
#include "protocols/rock_setup.hpp"
#include "protocols/stages/lab_test.hpp"
#include "protocols/stages/relax.hpp"
#include "record/world_pictures.hpp"

namespace creepdem {

namespace {

// Bond breaks on a load ramp are located to this fraction of the stress increment (and grouped
// within it): 2 kPa of a 2 MPa step.
constexpr double kLoadEventTolerance = 1e-3;

// A stage as the physical-time solver runs it: the shared record, the solver's counters, and the
// stage's platen and time limits.
struct ImplicitStage {
    CreepStageRecord record;
    std::uint64_t steps = 0, rejected = 0, cycles = 0, load_cycles = 0, cascade_cycles = 0, events = 0;
    std::uint64_t location_solves = 0;  // rejected trials that located a bond failure (secant)
    std::uint64_t load_events = 0, load_location_solves = 0;  // the same on the load ramp
    FirePlaten platen{0, 0.0};
    double t_end = 0.0, h_max = 0.0, t_event = 0.0;  // [s]
    double from_stress = 0.0, increment = 0.0;       // the load change [Pa]
};

// Why a solve sequence (a cascade, the load ramp) could not go on.
struct Trouble {
    CreepFailureKind kind;
    std::string reason;
};

// The physical-time multi-stage creep test: set-up and the quasi-static check, then per stage the load
// ramp (clock frozen) and the creep steps, then the report. One object holds what the stages share.
class PhysicalTimeCreepTest {
public:
    PhysicalTimeCreepTest(const Scenario& sc, const Specimen& sp, const RecorderOptions& options)
        : sc_(sc),
          p_(std::get<CreepProtocolDef>(sc.protocol)),
          options_(options),
          rock_(make_rock_world(sc, sp, 1.0)),
          world_(rock_.world),
          test_(rock_, sc, options, CreepHistory::columns({"step_h", "rejected_steps", "relaxation_cycles"}),
                {sc.output.history_every, 0, 1.0}) {
        CREEPDEM_ASSERT(p_.time_scale == 1.0);  // the scenario reader refuses time_scale with the implicit solver
        for (const auto& s : p_.stages) total_duration_ += s.duration;
    }

    int run() {
        try {
            set_up();
            for (std::size_t si = 0; si < p_.stages.size() && outcome_.running(); ++si) run_stage(si);
        } catch (const SimulationError& e) {
            test_.recorder().finish(world_, "failed", {{"protocol", "creep"}, {"solver", "implicit"}}, e.what());
            throw;
        }
        report();
        return kExitOk;
    }

private:
    // One history row (creep_report.hpp); returns the gauge readings it recorded.
    RockGauges sample() {
        test_.hold_clock(t_);
        test_.set_value("step_h", h_used_);
        test_.set_value("rejected_steps", static_cast<double>(rejected_total_));
        test_.set_value("relaxation_cycles", static_cast<double>(cycles_step_));
        return test_.sample();
    }

    void fail(CreepFailureKind kind, std::string reason) { outcome_.fail({kind, std::move(reason), test_.stage_number(), t_}); }
    void fail(const Trouble& trouble) { fail(trouble.kind, trouble.reason); }

    // Relaxation, the quasi-static check and the solver settings.
    void set_up() {
        sample();
        test_.snapshot();
        relax_steps_ = relax(test_, {p_.relax_ratio, p_.relax_max_steps}).steps;
        world_.set_time(0.0);
        ref_x_ = world_.particles().x;
        ref_y_ = world_.particles().y;
        if (options_.pictures) write_world_pictures(world_, options_.dir / "pictures", "initial", sc_.name + ": initial");

        // Quasi-static check (docs/theory/physical-time-creep.md §6): the fastest viscous time must be
        // >> the elastic wave transit time, estimated as (grain diameters across the height) x the
        // critical timestep.
        tau_min_ = shortest_viscous_time(world_);
        double r_mean = 0.0;
        for (double r : world_.particles().radius) r_mean += r / static_cast<double>(world_.particles().size());
        dt_explicit_ = world_.timestep();
        t_wave_ = rock_.h0 / (2.0 * r_mean) * world_.critical_timestep();
        if (!(tau_min_ >= 100.0 * t_wave_)) {
            throw InputError(fmt::format(
                "scenario '{}': solver = \"implicit\" needs a quasi-static problem: the shortest viscous time of the [contacts.creep] "
                "contacts, {:.3g} s, must be >= 100 x the elastic wave transit time {:.3g} s (it is {:.3g}x); use "
                "physical viscosities or solver = \"explicit\"",
                sc_.name, tau_min_, t_wave_, tau_min_ / t_wave_));
        }
        sample();

        // The coarse axial correction of the solves (fire.hpp): every two elastic transit times, with
        // the secant axial stiffness measured by the last load (none before the first).
        coarse_interval_ = std::max<std::uint64_t>(10, static_cast<std::uint64_t>(2.0 * t_wave_ / dt_explicit_));
        fs_.tolerance = p_.equilibrium_tolerance;  // cascades: real masses (the path of a cascade decides which bonds break)
        fs_.max_cycles = p_.max_relaxation_cycles;
        fs_creep_ = fs_;  // creep steps and load changes: fictitious masses (measured: a load solve took 30k
                          // cycles with real masses, 3.9k with scaled ones)
        fs_creep_.density_scaling = true;
        h_min_ = p_.min_step_factor * tau_min_;
        // Below this platen height the specimen has failed (failure_strain): solves stop there.
        collapse_y_ = world_.walls()[rock_.bottom].p0.y + (1.0 - p_.failure_strain) * rock_.h0;
    }

    // Cascade with the clock frozen: solves with the dashpots locked until a solve breaks no bond.
    std::optional<Trouble> cascade(ImplicitStage& st, const FirePlaten& platen) {
        std::uint64_t used = 0;
        const std::size_t first = world_.cracks().size();
        for (;;) {
            const std::size_t before = world_.cracks().size();
            const FireResult r = creep_step(world_, 0.0, fs_, platen);
            used += r.cycles;
            total_cycles_ += r.cycles;
            st.cascade_cycles += r.cycles;
            const std::size_t broken = world_.cracks().size() - first;
            if (r.collapsed)
                return Trouble{CreepFailureKind::Cascade,
                               fmt::format("runaway cascade: {} bonds broke and the specimen collapsed (axial strain past "
                                           "failure_strain = {:g})", broken, p_.failure_strain)};
            if (!r.converged)
                return Trouble{CreepFailureKind::Cascade,
                               fmt::format("runaway cascade: {} bonds broke and no equilibrium was found within "
                                           "max_relaxation_cycles = {}", broken, p_.max_relaxation_cycles)};
            if (used > p_.max_cascade_cycles)
                return Trouble{CreepFailureKind::Cascade,
                               fmt::format("runaway cascade: {} bonds broke and the cascade went on past max_cascade_cycles = {}",
                                           broken, p_.max_cascade_cycles)};
            if (world_.cracks().size() == before) return std::nullopt;
        }
    }

    FirePlaten platen_at(const ImplicitStage& st, double fraction) const {
        FirePlaten pl = st.platen;
        pl.applied_force_y = -(st.from_stress + fraction * st.increment) * rock_.area;
        return pl;
    }

    // The load change, clock frozen (dashpots locked): a quasi-static ramp of the platen stress from the
    // last stage's to this one's. Trial solves evaluate the bonds elastically; a bond that would break is
    // located on the ramp (secant on its failure ratio, linear in the load for an elastic response) to
    // kLoadEventTolerance of the increment, broken there with any other within it, and its cascade solved
    // (real masses, failure on) before the ramp goes on. So the cracks of a load change do not depend on
    // the solver's fictitious path or masses. Returns the cycles it took.
    std::uint64_t ramp_load(ImplicitStage& st) {
        std::uint64_t cycles_used = 0;
        double done = 0.0, trial = 1.0;
        bool elastic = true;
        const AssemblyPositions ramp_start = assembly_positions(world_, rock_.top);
        auto after_cascade = [&](std::optional<Trouble> trouble) {
            if (!trouble) return false;
            trouble->reason += ", at the load change";
            fail(*trouble);
            return true;
        };
        while (done < 1.0) {
            const double fraction = std::min(1.0, trial);
            const double d = fraction - done;
            FirePlaten pl = platen_at(st, fraction);  // the coarse correction with the last stage's stiffness
            pl.axial_stiffness = axial_stiffness_;
            pl.base_wall = rock_.bottom;
            pl.coarse_interval = coarse_interval_;
            const World backup = world_;
            const std::vector<BondRatio> before = bond_ratios(world_);
            const std::size_t cracks_before = world_.cracks().size();
            const std::optional<FireStart> guess =
                load_increment_ != 0.0 ? predicted_move(load_from_, load_to_, d * st.increment / load_increment_) : std::nullopt;
            world_.set_bond_failure(false);
            const FireResult r = creep_step(world_, 0.0, fs_creep_, pl, guess ? &*guess : nullptr);
            world_.set_bond_failure(true);
            st.load_cycles += r.cycles;
            total_cycles_ += r.cycles;
            cycles_used += r.cycles;
            if (r.collapsed) {
                fail(CreepFailureKind::Cascade,
                     fmt::format("the specimen collapsed under the stage load (axial strain past failure_strain = {:g})",
                                 p_.failure_strain));
                return cycles_used;
            }
            if (!r.converged) {
                fail(CreepFailureKind::NoEquilibrium, "no equilibrium under the stage load (dashpots locked)");
                return cycles_used;
            }
            const std::vector<BondRatio> after = bond_ratios(world_);
            const BondEventEstimate e = estimate_bond_events(before, after, d);
            if (e.first_crossing > d) {  // no located bond reached its strength
                done = fraction;
                trial = 1.0;
                if (world_.cracks().size() > cracks_before) {  // a bond of a model not located in time broke in the solve
                    elastic = false;
                    if (after_cascade(cascade(st, platen_at(st, done)))) return cycles_used;
                }
                continue;
            }
            elastic = false;
            if (d - e.first_crossing > kLoadEventTolerance) {  // retry to just past the first break
                world_ = backup;
                ++st.load_location_solves;
                trial = done + e.first_crossing + 0.5 * kLoadEventTolerance;
                continue;
            }
            break_bonds_due(world_, before, after, d, kLoadEventTolerance);
            done = fraction;
            trial = 1.0;
            ++st.load_events;
            if (after_cascade(cascade(st, platen_at(st, done)))) return cycles_used;
            test_.progress(std::min(1.0, t_ / total_duration_),
                          fmt::format("stage {} load ramp at {:.4g} MPa of {:.3g}, cracks {}, cycles {}", st.record.index,
                                      (st.from_stress + done * st.increment) / 1e6, target_ / 1e6,
                                      world_.crack_counts().total(), total_cycles_));
        }
        if (elastic) {  // an elastic load change: the predictor of the next one
            load_from_ = ramp_start;
            load_to_ = assembly_positions(world_, rock_.top);
            load_increment_ = st.increment;
        }
        return cycles_used;
    }

    // Creep steps to the end of the stage (see the top of this file): step control by the viscous-rate
    // indicator, bond failures located in time, cascades with the clock frozen.
    void creep_steps(ImplicitStage& st, const FirePlaten& creep_platen) {
        double h = h_min_, h_previous = 0.0;
        bool have_previous = false;
        std::vector<ViscousSample> previous_before;
        AssemblyPositions previous_positions;
        while (outcome_.running() && t_ < st.t_end * (1.0 - 1e-12)) {
            h = std::min(h, st.t_end - t_);
            const World backup = world_;
            const std::vector<ViscousSample> before = viscous_displacements(world_);
            const std::size_t cracks0 = world_.cracks().size();
            const AssemblyPositions positions_before = assembly_positions(world_, rock_.top);
            const std::optional<FireStart> predicted =
                have_previous ? predicted_move(previous_positions, positions_before, h / h_previous) : std::nullopt;
            const std::vector<BondRatio> ratios_before = bond_ratios(world_);
            // The trial step evaluates the located bonds elastically: their failures are located in time
            // below (secant on the failure ratio) before any is applied.
            world_.set_bond_failure(false);
            const FireResult r = creep_step(world_, h, fs_creep_, creep_platen, predicted ? &*predicted : nullptr);
            world_.set_bond_failure(true);
            total_cycles_ += r.cycles;
            st.cycles += r.cycles;
            const bool broke = world_.cracks().size() > cracks0;  // bonds not located in time break in the solve
            auto reject = [&](double factor) {
                world_ = backup;
                ++st.rejected;
                ++rejected_total_;
                h *= factor;
            };
            if (!r.converged) {
                reject(0.5);
                if (h < std::min(h_min_, st.t_event))
                    fail(CreepFailureKind::NoEquilibrium, fmt::format("cannot re-equilibrate (FIRE did not converge at h = {:.3g} s)", h));
                continue;
            }
            if (broke && h > st.t_event) {  // a break inside the solve: located in time by bisection
                reject(0.5);
                continue;
            }
            const std::vector<BondRatio> ratios_after = bond_ratios(world_);
            const BondEventEstimate bonds = estimate_bond_events(ratios_before, ratios_after, h);
            bool event = broke;
            if (bonds.first_crossing <= h) {
                // A bond would have broken inside the step, at first_crossing (secant in time). The event
                // is taken at the step's end when that is within t_event; else the step is retried to just
                // past the estimate.
                if (h - bonds.first_crossing > st.t_event) {
                    const double aim = bonds.first_crossing + 0.5 * st.t_event;
                    reject(1.0);
                    ++st.location_solves;
                    h = aim;
                    continue;
                }
                event = true;
            } else if (bonds.time_to_failure <= st.t_event) {
                event = true;  // one reaches its strength within the time tolerance
            }
            const std::vector<ViscousSample> after = viscous_displacements(world_);
            const double rho = have_previous ? viscous_rate_indicator(previous_before, before, after, h_previous, h) : 0.0;
            if (!event && have_previous && rho > 2.0 * p_.rate_tolerance && h > h_min_) {
                reject(std::max(0.3, 0.9 * p_.rate_tolerance / rho));
                h = std::max(h, h_min_);
                continue;
            }
            t_ += h;
            world_.set_time(t_);
            ++st.steps;
            h_used_ = h;
            cycles_step_ = r.cycles;
            if (event) {
                ++st.events;
                break_bonds_due(world_, ratios_before, ratios_after, h, st.t_event);
                const std::size_t n_before = world_.cracks().size();
                const std::optional<Trouble> trouble = cascade(st, st.platen);
                events_.push_back({{"stage", st.record.index},
                                   {"physical_time_s", t_},
                                   {"bonds_broken", world_.cracks().size() - cracks0},
                                   {"in_cascade", world_.cracks().size() - n_before}});
                if (trouble) fail(*trouble);
                h = h_min_;
                have_previous = false;
            } else {
                const double growth = have_previous ? std::clamp(0.9 * p_.rate_tolerance / std::max(rho, 1e-300), 0.3, 2.0) : 2.0;
                previous_before = before;
                previous_positions = positions_before;
                h_previous = h;
                have_previous = true;
                h = std::clamp(h * growth, h_min_, st.h_max);
                // Bond proximity (PSC, Potyondy 2007): aim the next step at the first bond's failure time
                // at its present rate, a little past it, so the next trial brackets it.
                h = std::min(h, bonds.time_to_failure + 0.5 * st.t_event);
            }
            const RockGauges g = sample();
            if (outcome_.running() && g.axial_strain >= p_.failure_strain) {
                fail(CreepFailureKind::FailureStrain, fmt::format("axial strain reached failure_strain = {:g}", p_.failure_strain));
            }
            test_.progress(std::min(1.0, t_ / total_duration_),
                          fmt::format("stage {} ({:.3g} MPa) {:.4g} h, h = {:.3g} s, strain {:.4g}%, cracks {}, cycles {}",
                                      st.record.index, target_ / 1e6, t_ / 3600.0, h_used_, 100 * g.axial_strain,
                                      world_.crack_counts().total(), total_cycles_));
        }
    }

    void run_stage(std::size_t si) {
        const HistoryTable& hist = test_.history();
        ImplicitStage st;
        st.record.index = si + 1;
        st.record.stress = p_.stages[si].stress;
        st.record.duration = p_.stages[si].duration;
        st.record.start_time = t_;
        st.record.first_row = hist.num_rows() - 1;
        st.record.cracks_before = world_.crack_counts().total();
        test_.begin_load_stage(st.record.stress);
        target_ = st.record.stress;
        st.platen = FirePlaten{rock_.top, -target_ * rock_.area};
        st.platen.collapse_y = collapse_y_;
        st.t_end = t_ + st.record.duration;
        st.h_max = p_.max_step_fraction * st.record.duration;
        st.t_event = p_.event_time_tolerance * st.record.duration;
        st.from_stress = si > 0 ? p_.stages[si - 1].stress : 0.0;
        st.increment = target_ - st.from_stress;

        cycles_step_ = ramp_load(st);
        h_used_ = 0.0;
        const RockGauges held = sample();
        st.record.held_row = hist.num_rows() - 1;
        // The creep steps' platen: with the coarse axial correction (fire.hpp), the specimen's axial
        // stiffness measured by this load (stress over strain: secant, from the unloaded start), applied
        // once per elastic transit time.
        if (held.axial_strain > 0.0 && held.axial_stress > 0.0)
            axial_stiffness_ = held.axial_stress * rock_.area / (held.axial_strain * rock_.h0);
        FirePlaten creep_platen = st.platen;
        creep_platen.axial_stiffness = axial_stiffness_;
        creep_platen.base_wall = rock_.bottom;
        creep_platen.coarse_interval = coarse_interval_;
        creep_steps(st, creep_platen);

        st.record.last_row = hist.num_rows() - 1;
        st.record.cracks_after = world_.crack_counts().total();
        stages_.push_back(st);
        test_.snapshot();
        write_stage_pictures(world_, options_, sc_.name, st.record, !outcome_.running(), t_, PictureReference{ref_x_, ref_y_});
    }

    // Per-stage analysis, the cost figures, summary.json, the plot and the closing lines.
    void report() {
        const HistoryTable& hist = test_.history();
        nlohmann::json stage_json = nlohmann::json::array();
        std::vector<CreepStageRecord> records;
        for (const auto& st : stages_) {
            nlohmann::json j = creep_stage_json(hist, st.record, analyse_creep_stage(hist, st.record, 2));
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
        const double k_explicit = tau_min_ / (separation * t_wave_);
        const double explicit_cycles = total_duration_ / (k_explicit * dt_explicit_);
        const auto counts = world_.crack_counts();
        nlohmann::json results = {{"protocol", "creep"},
                                  {"solver", "implicit"},
                                  {"bonds_installed", rock_.bonds},
                                  {"creep_contacts", rock_.creep_contacts},
                                  {"relaxation_steps", relax_steps_},
                                  {"shortest_viscous_time_s", tau_min_},
                                  {"wave_transit_time_s", t_wave_},
                                  {"total_cycles", total_cycles_},
                                  {"rejected_steps", rejected_total_},
                                  {"explicit_cycles_estimate", explicit_cycles},
                                  {"explicit_estimate_meaning",
                                   "time-scaled explicit run at separation tau_min/(k t_wave) = 40, the paper's"},
                                  {"speed_up_vs_explicit_estimate",
                                   total_cycles_ > 0 ? explicit_cycles / static_cast<double>(total_cycles_) : 0.0},
                                  {"real_time_explicit_cycles", total_duration_ / dt_explicit_},
                                  {"stages", stage_json},
                                  {"events", events_},
                                  {"cracks_tension", counts.tension},
                                  {"cracks_shear", counts.shear}};
        add_creep_outcome(results, outcome_);
        test_.recorder().finish(world_, "completed", results);
        write_creep_plot(hist, records, fmt::format("{}: multi-stage creep in physical time (implicit)", sc_.name), options_.dir);

        for (const auto& s : stage_json) {
            std::fprintf(stderr, "  stage %d  %5.1f MPa: instantaneous %.4g%%, creep %.4g%%, cracks %d, %llu steps (%llu rejected), %llu cycles\n",
                         s["stage"].get<int>(), s["stress_Pa"].get<double>() / 1e6, 100 * s["instantaneous_strain"].get<double>(),
                         100 * s["creep_strain"].get<double>(), s["cracks_formed"].get<int>(),
                         static_cast<unsigned long long>(s["creep_steps"].get<std::uint64_t>()),
                         static_cast<unsigned long long>(s["rejected_steps"].get<std::uint64_t>()),
                         static_cast<unsigned long long>(s["load_cycles"].get<std::uint64_t>() + s["step_cycles"].get<std::uint64_t>() +
                                                         s["cascade_cycles"].get<std::uint64_t>()));
        }
        std::fprintf(stderr, "%s: %llu cycles in all; explicit time-scaled estimate %.3g (speed-up %.3g)\n", sc_.name.c_str(),
                     static_cast<unsigned long long>(total_cycles_), explicit_cycles,
                     total_cycles_ ? explicit_cycles / static_cast<double>(total_cycles_) : 0.0);
        if (outcome_.failure) print_creep_failure(sc_.name, *outcome_.failure, 4);
        std::fprintf(stderr, "%s: results in %s\n", sc_.name.c_str(), options_.dir.string().c_str());
    }

    const Scenario& sc_;
    const CreepProtocolDef& p_;
    const RecorderOptions& options_;
    RockWorld rock_;
    World& world_;
    LabTest test_;
    // Clock, load and the history's solver columns.
    double t_ = 0.0, target_ = 0.0, h_used_ = 0.0, total_duration_ = 0.0;
    std::uint64_t rejected_total_ = 0, cycles_step_ = 0, total_cycles_ = 0, relax_steps_ = 0;
    // Set-up: time scales, solver settings.
    double tau_min_ = 0.0, t_wave_ = 0.0, dt_explicit_ = 0.0, h_min_ = 0.0, collapse_y_ = 0.0;
    double axial_stiffness_ = 0.0;  // secant axial stiffness of the last load [N/m] (coarse correction)
    std::uint64_t coarse_interval_ = 10;
    FireSettings fs_, fs_creep_;
    // The last elastic load change's move, for the next one's predictor.
    AssemblyPositions load_from_, load_to_;
    double load_increment_ = 0.0;
    std::vector<double> ref_x_, ref_y_;
    std::vector<ImplicitStage> stages_;
    nlohmann::json events_ = nlohmann::json::array();
    CreepOutcome outcome_;
};

}  // namespace

int run_creep_implicit(const Scenario& sc, const Specimen& sp, const RecorderOptions& options) {
    return PhysicalTimeCreepTest(sc, sp, options).run();
}

}  // namespace creepdem
