#include "protocols/stages/physical_time_creep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/duration_text.hpp"

namespace creepdem {

namespace {

// Bond breaks on a load ramp are located to this fraction of the stress increment (and grouped
// within it): 2 kPa of a 2 MPa step.
constexpr double kLoadEventTolerance = 1e-3;

}  // namespace

PhysicalTimeCreep::PhysicalTimeCreep(LabTest& test, const PhysicalTimeSettings& settings)
    : test_(test), world_(test.world()), s_(settings), t_(test.physical_time()) {
    test_.hold_clock(t_);
    // Quasi-static check (docs/theory/physical-time-creep.md §6): the fastest viscous time must be
    // >= 100 x the elastic wave transit time, the height over the P-wave speed of the specimen.
    tau_min_ = creepdem::shortest_viscous_time(world_);
    dt_explicit_ = world_.timestep();
    t_wave_ = creepdem::wave_transit_time(world_, rock().h0, rock().area * rock().h0);
    if (!(tau_min_ >= 100.0 * t_wave_)) {
        throw KeyedInputError("protocol.solver", fmt::format(
            "\"implicit\" needs a quasi-static problem: the shortest viscous time of the [contacts.creep] "
            "contacts, {:.3g} s, must be >= 100 x the elastic wave transit time {:.3g} s (it is {:.3g}x); use "
            "physical viscosities or solver = \"explicit\"",
            tau_min_, t_wave_, tau_min_ / t_wave_));
    }
    // The coarse axial correction of the solves (fire.hpp), with the secant axial stiffness measured
    // by the last load (none before the first): every 2 H/d cycles, H/d the grain diameters across the
    // height (a solver setting, measured; a FIRE cycle is not a time step of the real masses, and a
    // wave crosses H/d grains in about H/d critical steps of the scaled ones).
    double r_mean = 0.0;
    for (double r : world_.particles().radius) r_mean += r / static_cast<double>(world_.particles().size());
    const double grains_across = rock().h0 / (2.0 * r_mean);
    coarse_interval_ = std::max<std::uint64_t>(
        10, static_cast<std::uint64_t>(2.0 * grains_across * world_.critical_timestep() / dt_explicit_));
    fs_.tolerance = s_.equilibrium_tolerance;  // cascades: real masses (the path of a cascade decides which bonds break)
    fs_.max_cycles = s_.max_relaxation_cycles;
    fs_creep_ = fs_;  // creep steps and load changes: fictitious masses (measured: a load solve took 30k
                      // cycles with real masses, 3.9k with scaled ones)
    fs_creep_.density_scaling = true;
    h_min_ = s_.min_step_factor * tau_min_;
    // The rate indicator's floor (implicit_creep.hpp): its noise, about 2 x the equilibrium tolerance
    // relative to the viscous displacement, must stay a tenth of the rate tolerance; never coarser than
    // 1e-3 (a step's viscous increment below 1e-3 of the displacement is not controlled), never below 1e-6.
    rate_floor_ = std::min(1e-3, std::max(1e-6, 20.0 * s_.equilibrium_tolerance / std::max(s_.rate_tolerance, 1e-12)));
    // Below this platen height the specimen has failed (failure_strain): solves stop there.
    collapse_y_ = world_.walls()[rock().bottom].p0.y + (1.0 - s_.failure_strain) * rock().h0;
}

RockGauges PhysicalTimeCreep::sample() {
    test_.hold_clock(t_);
    test_.set_value("step_h", h_used_);
    test_.set_value("rejected_steps", static_cast<double>(rejected_total_));
    test_.set_value("relaxation_cycles", static_cast<double>(cycles_step_));
    return test_.sample();
}

void PhysicalTimeCreep::fail(PhysicalTimeHoldResult& st, CreepFailureKind kind, std::string reason) {
    st.stop = HoldStop::Failure;
    st.failure = CreepFailure{kind, std::move(reason), test_.stage_number(), t_};
}

std::optional<PhysicalTimeCreep::Trouble> PhysicalTimeCreep::cascade(std::uint64_t& cascade_cycles,
                                                                     const std::optional<FirePlaten>& platen) {
    std::uint64_t used = 0;
    const std::size_t first = world_.cracks().size();
    // Each round has two solves, both with failure on and friction following the path:
    // 1. the dynamic event, real masses (its path decides which bonds break), until the grains are at
    //    rest: the platen's force error aside, which the specimen's slow axial mode removes only after
    //    ~1.4x the cycles (traced: the grains' ratio at 1e-6 after ~3,600 cycles, the platen's after ~5,000);
    // 2. with a force-controlled platen, its settling as in a creep step: fictitious masses and the
    //    coarse axial correction once a load has measured the stiffness.
    FireSettings dynamic = fs_;
    if (platen) dynamic.platen_tolerance = std::numeric_limits<double>::infinity();
    std::optional<FirePlaten> settle;
    if (platen) settle = with_coarse_correction(*platen);
    auto solve = [&](const FireSettings& fs, const std::optional<FirePlaten>& pl) -> std::optional<Trouble> {
        const FireResult r = creep_step(world_, 0.0, fs, pl, nullptr, TrialStep::Cascade);
        used += r.cycles;
        total_cycles_ += r.cycles;
        cascade_cycles += r.cycles;
        const std::size_t broken = world_.cracks().size() - first;
        if (r.collapsed)
            return Trouble{CreepFailureKind::Cascade,
                           fmt::format("runaway cascade: {} bonds broke and the specimen collapsed (axial strain past "
                                       "failure_strain = {:g})", broken, s_.failure_strain)};
        if (!r.converged)
            return Trouble{CreepFailureKind::Cascade,
                           fmt::format("runaway cascade: {} bonds broke and no equilibrium was found within "
                                       "max_relaxation_cycles = {}", broken, s_.max_relaxation_cycles)};
        if (used > s_.max_cascade_cycles)
            return Trouble{CreepFailureKind::Cascade,
                           fmt::format("runaway cascade: {} bonds broke and the cascade went on past max_cascade_cycles = {}",
                                       broken, s_.max_cascade_cycles)};
        return std::nullopt;
    };
    for (;;) {
        const std::size_t before = world_.cracks().size();
        if (auto trouble = solve(dynamic, platen)) return trouble;
        if (world_.cracks().size() != before) continue;
        if (!platen) return std::nullopt;
        if (auto trouble = solve(fs_creep_, settle)) return trouble;
        if (world_.cracks().size() == before) return std::nullopt;
    }
}

FirePlaten PhysicalTimeCreep::with_coarse_correction(FirePlaten pl) const {
    pl.axial_stiffness = axial_stiffness_;  // 0 before a load has measured it: no correction (fire.hpp)
    pl.base_wall = rock().bottom;
    pl.coarse_interval = coarse_interval_;
    return pl;
}

FirePlaten PhysicalTimeCreep::platen_at(const PhysicalTimeHoldResult& st, double fraction) const {
    FirePlaten pl = st.platen;
    pl.applied_force_y = -(st.from_stress + fraction * st.increment) * rock().area;
    return pl;
}

// The load change, clock frozen (dashpots locked): a quasi-static ramp of the platen stress from the
// last stage's to this one's. Trial solves evaluate the bonds elastically; a bond that would break is
// located on the ramp to kLoadEventTolerance of the increment (LoadRampLocator, which says where each
// trial goes), broken there with any other within it, and its cascade solved (real masses, failure on)
// before the ramp goes on. So the cracks of a load change do not depend on the solver's fictitious
// path or masses. Each trial starts at a step boundary (a committed state): an interrupt stops the
// ramp there and a resumed run goes on from the same trial.
void PhysicalTimeCreep::ramp_load(CreepLoop& loop) {
    PhysicalTimeHoldResult& st = loop.st;
    LoadRampLocator& ramp = loop.ramp;
    auto after_cascade = [&](std::optional<Trouble> trouble) {
        if (!trouble) return false;
        trouble->reason += ", at the load change";
        fail(st, *trouble);
        return true;
    };
    while (!ramp.finished()) {
        test_.step_boundary(loop);
        if (ramp.trials() >= s_.max_load_solves) {
            fail(st, CreepFailureKind::NoEquilibrium,
                 fmt::format("the load ramp did not reach the stage load within max_load_solves = {} trial solves (it "
                             "stood at {:.4g} MPa of {:.4g} after {} located breaks): the specimen fails progressively "
                             "under the load change",
                             s_.max_load_solves, (st.from_stress + ramp.done() * st.increment) / 1e6, target_ / 1e6,
                             ramp.breaks()));
            return;
        }
        const double fraction = ramp.trial();
        const double d = ramp.increment();
        const FirePlaten pl = with_coarse_correction(platen_at(st, fraction));  // with the last stage's stiffness
        const World backup = world_;
        const std::vector<BondRatio> before = bond_ratios(world_);
        const std::size_t cracks_before = world_.cracks().size();
        std::optional<FireStart> guess =
            load_increment_ != 0.0 ? predicted_move(load_from_, load_to_, d * st.increment / load_increment_) : std::nullopt;
        if (guess) drop_escaped_grains(*guess);
        world_.set_bond_failure(false);
        // Friction follows the solve's path here, as in a cascade (TrialStep::Cascade): a return mapping
        // over a whole load change made FIRE diverge near the strength (docs/creep-physical-time.md,
        // "Friction in the solves"). The Burgers networks are locked elastic from the committed state.
        const FireResult r = creep_step(world_, 0.0, fs_creep_, pl, guess ? &*guess : nullptr, TrialStep::Cascade);
        world_.set_bond_failure(true);
        st.load_cycles += r.cycles;
        total_cycles_ += r.cycles;
        loop.ramp_cycles += r.cycles;
        if (r.collapsed) {
            fail(st, CreepFailureKind::Cascade,
                 fmt::format("the specimen collapsed under the stage load (axial strain past failure_strain = {:g})",
                             s_.failure_strain));
            return;
        }
        if (!r.converged) {
            fail(st, CreepFailureKind::NoEquilibrium, "no equilibrium under the stage load (dashpots locked)");
            return;
        }
        const std::vector<BondRatio> after = bond_ratios(world_);
        test_.progress(0.0, fmt::format("stage {} load ramp at {:.4g} MPa of {:.3g} (trial to {:.4g} MPa), {} breaks located "
                                        "in {} trials, cracks {}, cycles {}",
                                        st.record.index, (st.from_stress + ramp.done() * st.increment) / 1e6, target_ / 1e6,
                                        (st.from_stress + fraction * st.increment) / 1e6, st.load_events,
                                        st.load_location_solves, world_.crack_counts().total(), total_cycles_));
        switch (ramp.judge(before, after, world_.cracks().size() > cracks_before)) {
            case LoadRampLocator::Verdict::Reached: break;
            case LoadRampLocator::Verdict::Cascade:  // a bond of a model not located in time broke in the solve
                if (after_cascade(cascade(st.cascade_cycles, platen_at(st, ramp.done())))) return;
                break;
            case LoadRampLocator::Verdict::Retry:
                world_ = backup;
                ++st.load_location_solves;
                break;
            case LoadRampLocator::Verdict::Break:
                break_bonds_due(world_, before, after, d, ramp.tolerance());
                ++st.load_events;
                if (after_cascade(cascade(st.cascade_cycles, platen_at(st, ramp.done())))) return;
                break;
        }
    }
    if (ramp.elastic()) {  // an elastic load change: the predictor of the next one
        load_from_ = loop.ramp_start;
        load_to_ = assembly_positions(world_, rock().top);
        load_increment_ = st.increment;
    }
}

// Creep steps to the end of the stage (see the top of this file): step control by the viscous-rate
// indicator, bond failures located in time, cascades with the clock frozen.
void PhysicalTimeCreep::creep_steps(CreepLoop& loop) {
    PhysicalTimeHoldResult& st = loop.st;
    const FirePlaten& creep_platen = loop.platen;
    double& h = loop.h;
    double& h_previous = loop.h_previous;
    bool& have_previous = loop.have_previous;
    std::vector<ViscousSample>& previous_before = loop.previous_before;
    AssemblyPositions& previous_positions = loop.previous_positions;
    while (running(st) && t_ < st.t_end * (1.0 - 1e-12)) {
        test_.step_boundary(loop);
        h = std::min(h, st.t_end - t_);
        const World backup = world_;
        const std::vector<ViscousSample> before = viscous_displacements(world_);
        const std::size_t cracks0 = world_.cracks().size();
        const AssemblyPositions positions_before = assembly_positions(world_, rock().top);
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
            loop.failed_steps.failed(h);
            reject(0.5);
            if (h < std::min(h_min_, st.t_event))
                fail(st, CreepFailureKind::NoEquilibrium, fmt::format("cannot re-equilibrate (FIRE did not converge at h = {:.3g} s)", h));
            continue;
        }
        if (broke && h > st.t_event) {  // a break inside the solve: located in time by bisection
            reject(0.5);
            continue;
        }
        const std::vector<BondRatio> ratios_after = bond_ratios(world_);
        const BondEventEstimate bonds = estimate_bond_events(ratios_before, ratios_after, h);
        const StepEventVerdict verdict = judge_step_events(bonds, broke, h, st.t_event);
        if (verdict.kind == StepEventVerdict::Kind::Retry) {  // to just past the estimated crossing
            reject(1.0);
            ++st.location_solves;
            h = verdict.retry_h;
            continue;
        }
        const bool event = verdict.kind == StepEventVerdict::Kind::Event;
        const std::vector<ViscousSample> after = viscous_displacements(world_);
        const double rho =
            have_previous ? viscous_rate_indicator(previous_before, before, after, h_previous, h, rate_floor_) : 0.0;
        if (!event && have_previous && rho > 2.0 * s_.rate_tolerance && h > h_min_) {
            reject(std::max(0.3, 0.9 * s_.rate_tolerance / rho));
            h = std::max(h, h_min_);
            continue;
        }
        t_ += h;
        world_.set_time(t_);
        ++st.steps;
        h_used_ = h;
        cycles_step_ = r.cycles;
        loop.failed_steps.accept();
        if (event) {
            ++st.events;
            break_bonds_due(world_, ratios_before, ratios_after, h, st.t_event);
            const std::size_t n_before = world_.cracks().size();
            const std::optional<Trouble> trouble = cascade(st.cascade_cycles, st.platen);
            events_.push_back({{"stage", st.record.index},
                               {"physical_time_s", t_},
                               {"bonds_broken", world_.cracks().size() - cracks0},
                               {"in_cascade", world_.cracks().size() - n_before}});
            if (trouble) fail(st, *trouble);
            h = h_min_;
            have_previous = false;
        } else {
            const double growth = have_previous ? std::clamp(0.9 * s_.rate_tolerance / std::max(rho, 1e-300), 0.3, 2.0) : 2.0;
            previous_before = before;
            previous_positions = positions_before;
            h_previous = h;
            have_previous = true;
            h = loop.failed_steps.limit(std::clamp(h * growth, h_min_, st.h_max));
            // Bond proximity (PSC, Potyondy 2007): aim the next step at the first bond's failure time
            // at its present rate, a little past it, so the next trial brackets it.
            h = std::min(h, bonds.time_to_failure + 0.5 * st.t_event);
        }
        const RockGauges g = sample();
        if (running(st) && g.axial_strain >= s_.failure_strain) {
            fail(st, CreepFailureKind::FailureStrain, fmt::format("axial strain reached failure_strain = {:g}", s_.failure_strain));
        }
        test_.progress((t_ - st.record.start_time) / st.record.duration,
                      fmt::format("stage {} ({:.3g} MPa) {} of {}, h = {}, strain {:.4g}%, cracks {}, cycles {}",
                                  st.record.index, target_ / 1e6, format_physical_duration(t_ - st.record.start_time),
                                  format_physical_duration(st.record.duration), format_physical_duration(h_used_),
                                  100 * g.axial_strain, world_.crack_counts().total(), total_cycles_));
    }
}


PhysicalTimeHoldResult PhysicalTimeCreep::hold(double stress, double duration) {
    if (auto done = test_.replayed_result<PhysicalTimeHoldResult>()) return *done;
    CreepLoop loop;
    if (!test_.resumed(loop)) start_hold(loop, stress, duration);
    try {
        if (loop.loading) {
            ramp_load(loop);
            finish_load(loop);
        }
        creep_steps(loop);
    } catch (const BlowUpError& e) {  // where in the test it happened, and that a checkpoint is there
        throw BlowUpError(fmt::format("stage {} ({:g} MPa), {} at physical time {}: {}", loop.st.record.index,
                                      target_ / 1e6, loop.loading ? "in the load change" : "in a creep step or its cascade",
                                      format_physical_duration(t_), e.what()),
                          e.particle());
    }
    PhysicalTimeHoldResult& st = loop.st;
    st.record.last_row = test_.last_row();
    st.record.cracks_after = world_.crack_counts().total();
    last_stress_ = stress;
    return test_.completed(st);
}

// The hold's limits and its load change's start.
void PhysicalTimeCreep::start_hold(CreepLoop& loop, double stress, double duration) {
    PhysicalTimeHoldResult& st = loop.st;
    test_.begin_load_stage(stress);
    st.record.index = static_cast<std::size_t>(test_.stage_number());
    st.record.stress = stress;
    st.record.duration = duration;
    st.record.start_time = t_;
    st.record.first_row = test_.last_row();
    st.record.cracks_before = world_.crack_counts().total();
    target_ = st.record.stress;
    st.platen = FirePlaten{rock().top, -target_ * rock().area};
    st.platen.collapse_y = collapse_y_;
    if (const auto& c = test_.confinement()) {
        // The confining stress on the side walls, as forces over the platen gap at the hold's start
        // (the gap changes by the creep strain, < 1 %, within a hold).
        const auto walls = world_.walls();
        const double side = (walls[rock().top].p0.y - walls[rock().bottom].p0.y) * world_.settings().thickness;
        st.platen.side_walls = {{*rock().left_wall, c->stress * side}, {*rock().right_wall, -c->stress * side}};
    }
    st.t_end = t_ + st.record.duration;
    st.h_max = s_.max_step_fraction * st.record.duration;
    st.t_event = s_.event_time_tolerance * st.record.duration;
    st.from_stress = last_stress_;
    st.increment = target_ - st.from_stress;
    loop.loading = true;
    loop.ramp = LoadRampLocator(kLoadEventTolerance);
    loop.ramp_start = assembly_positions(world_, rock().top);
    loop.ramp_cycles = 0;
}

// After the load change: the held row, the axial stiffness it measured, the creep steps' platen.
void PhysicalTimeCreep::finish_load(CreepLoop& loop) {
    PhysicalTimeHoldResult& st = loop.st;
    loop.loading = false;
    cycles_step_ = loop.ramp_cycles;
    h_used_ = 0.0;
    const RockGauges held = sample();
    st.record.held_row = test_.last_row();
    st.loaded = assembly_positions(world_, rock().top);
    // The creep steps' platen: with the coarse axial correction (fire.hpp), the specimen's axial
    // stiffness measured by this load (stress over strain: secant, from the unloaded start), applied
    // once per elastic transit time.
    if (held.axial_strain > 0.0 && held.axial_stress > 0.0)
        axial_stiffness_ = held.axial_stress * rock().area / (held.axial_strain * rock().h0);
    loop.platen = with_coarse_correction(st.platen);
    loop.h = h_min_;
}


}  // namespace creepdem
