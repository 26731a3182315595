// The uniaxial loading in physical time (docs/uniaxial-physical-time.md): the platens approach each
// other at the test's strain rate, each by v h in a loading step of physical length h (v = rate H0 / 2),
// and the step is a creep step of h (the exact exponential update of every Burgers contact over h,
// implicit_creep.hpp) solved to equilibrium by FIRE with the platens held where the step put them. So
// the dashpots flow for the test's real duration: at a laboratory rate a specimen with viscosities of
// hours creeps while it is loaded, which an explicit test at 0.5 /s cannot show.
//
// Each step is solved in two parts: the platens' move with the dashpots locked and friction following
// the solve (as the load ramp of a hold), then the creep step of h at fixed platens (a return mapping
// over a load increment made FIRE diverge: tried, a specimen at 0.02 % strain blew apart). The split
// is first order in h / tau, which strain_increment keeps small (h = 3 s at the laboratory rate
// against a Kelvin time of 2,160 s). The guess of the first part is the affine strain increment.
//
// Step control: h = strain_increment / rate, shortened to aim at the first bond's failure at its
// present rate (as in a creep hold). A step in which a bond would break is rejected and retried to
// just past the secant estimate of the moment (in time, so in strain) until it is located to
// event_strain_tolerance; the bonds due are broken and their cascade solved with the clock frozen,
// the platens fixed and real masses, until a solve breaks nothing. History: one row per loading step.

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/duration_text.hpp"
#include "protocols/stages/physical_time_creep.hpp"

namespace creepdem {

namespace {

// What the loading carries from step to step (a checkpoint saves it).
struct LoadingLoop {
    StrainRampResult r;
    std::uint64_t steps = 0;
    double h = 0.0;
    FailedStepMemory failed_steps;  // the loading steps whose solves did not converge
    template <class Archive>
    void serialize(Archive& a) {
        raw_all(a, r, steps, h, failed_steps);
    }
};

// The first guess of a loading step's solve: the affine axial strain increment de about the
// specimen's mid-height, with the platens' move (FireStart::wall_moves).
FireStart loading_guess(const World& world, double de, double mid_y) {
    const ParticleStore& p = world.particles();
    FireStart s;
    s.dx.assign(p.size(), 0.0);
    s.dtheta.assign(p.size(), 0.0);
    s.dy.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) s.dy[i] = -de * (p.y[i] - mid_y);
    return s;
}

}  // namespace

StrainRampResult PhysicalTimeCreep::strain_ramp(const StrainRamp& stage, const PhysicalTimeLoading& loading,
                                                const RampObserver& observer) {
    if (auto done = test_.replayed_result<StrainRampResult>()) return *done;
    LoadingLoop loop;
    if (!test_.resumed(loop)) {
        loop.r.first_row = test_.last_row();
        loop.h = loading.strain_increment / stage.strain_rate;
    }
    StrainRampResult& r = loop.r;
    const double rate = stage.strain_rate;
    const double v = rate * rock().h0 / 2.0;                      // each platen [m/s]
    const double h_max = loading.strain_increment / rate;         // [s]
    const double t_event = loading.event_strain_tolerance / rate;  // [s]
    const std::uint32_t top = rock().top, bottom = rock().bottom;
    std::uint64_t cascade_cycles = 0;
    while (true) {
        test_.step_boundary(loop);
        if (stage.max_steps && loop.steps >= stage.max_steps) {
            r.stop = RampStop::StepLimit;
            break;
        }
        double& h = loop.h;
        const World backup = world_;
        const std::vector<BondRatio> ratios_before = bond_ratios(world_);
        const std::size_t cracks0 = world_.cracks().size();
        const auto walls = world_.walls();
        FireStart guess = loading_guess(world_, rate * h, 0.5 * (walls[top].p0.y + walls[bottom].p0.y));
        guess.wall_moves = {{top, -v * h}, {bottom, v * h}};
        world_.set_bond_failure(false);
        // The platens' move with the dashpots locked and friction following the solve (as a load
        // change of a hold), then the creep step of h at fixed platens: a return mapping over a load
        // increment made FIRE diverge (docs/creep-physical-time.md, "Friction in the solves").
        FireResult solve = creep_step(world_, 0.0, fs_creep_, std::nullopt, &guess, TrialStep::Cascade);
        if (solve.converged) {
            const FireResult creep = creep_step(world_, h, fs_creep_, std::nullopt);
            solve.converged = creep.converged;
            solve.cycles += creep.cycles;
        }
        world_.set_bond_failure(true);
        total_cycles_ += solve.cycles;
        const bool broke = world_.cracks().size() > cracks0;  // bonds not located in time break in the solve
        auto reject = [&](double factor) {
            world_ = backup;
            ++rejected_total_;
            h *= factor;
        };
        if (!solve.converged) {
            loop.failed_steps.failed(h);
            reject(0.5);
            if (h < t_event)
                throw SimulationError(fmt::format(
                    "scenario '{}': no equilibrium of the loading step at strain {:.4g}% even at a step of {:.3g} s "
                    "(FIRE did not converge within max_relaxation_cycles = {})",
                    test_.name(), 100 * test_.last_sample().gauges.axial_strain, h / 0.5, s_.max_relaxation_cycles));
            continue;
        }
        if (broke && h > t_event) {
            reject(0.5);
            continue;
        }
        const std::vector<BondRatio> ratios_after = bond_ratios(world_);
        const BondEventEstimate bonds = estimate_bond_events(ratios_before, ratios_after, h);
        const StepEventVerdict verdict = judge_step_events(bonds, broke, h, t_event);
        if (verdict.kind == StepEventVerdict::Kind::Retry) {  // to just past the first break
            reject(1.0);
            h = verdict.retry_h;
            continue;
        }
        const bool event = verdict.kind == StepEventVerdict::Kind::Event;
        t_ += h;
        world_.set_time(t_);
        ++loop.steps;
        h_used_ = h;
        cycles_step_ = solve.cycles;
        loop.failed_steps.accept();
        bool runaway = false;
        if (event) {
            break_bonds_due(world_, ratios_before, ratios_after, h, t_event);
            const std::size_t n_before = world_.cracks().size();
            const std::optional<Trouble> trouble = cascade(cascade_cycles, std::nullopt);
            events_.push_back({{"stage", test_.stage_number()},
                               {"physical_time_s", t_},
                               {"bonds_broken", world_.cracks().size() - cracks0},
                               {"in_cascade", world_.cracks().size() - n_before}});
            runaway = trouble.has_value();
        }
        // Bond proximity (as in a creep hold): aim at the first bond's failure at its present rate, a
        // little past it, so the next trial brackets it.
        // Not past the cap of the steps whose solves failed (failed_step_memory.hpp).
        h = std::max(t_event, loop.failed_steps.limit(std::min(h_max, bonds.time_to_failure + 0.5 * t_event)));
        const RockGauges g = sample();
        const double strain = g.axial_strain, stress = g.axial_stress;
        const bool new_peak = book_ramp_sample(r, g, world_.crack_counts().total());
        if (observer) observer({world_, g, new_peak, r});
        const RampProgress at = ramp_progress(stage, r, strain, stress);
        test_.progress(at.fraction,
                       fmt::format("physical time {}, strain {:.4g}% stress {:.4g} MPa, cracks {}, cycles {}",
                                   format_physical_duration(t_), 100 * strain, stress / 1e6, world_.crack_counts().total(),
                                   total_cycles_),
                       at.end_known);
        if (runaway) {
            r.stop = RampStop::Cascade;
            break;
        }
        if (const auto stop = ramp_stop_at(stage, r, g)) {
            r.stop = *stop;
            break;
        }
    }
    r.steps = loop.steps;
    r.last_row = test_.last_row();
    return test_.completed(r);
}

}  // namespace creepdem
