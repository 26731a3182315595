#include "protocols/implicit_creep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <type_traits>

#include "core/error.hpp"
#include "engine/models/contact_model.hpp"

namespace creepdem {

namespace {

// Calls f(table, with_wall) for the ball table, then the wall table, of every model with creep steps
// (CreepStepModel), in model-list order.
template <class F>
void for_each_creep_table(World& world, F&& f) {
    for_each_model<ModelList>([&](auto, auto tag) {
        using M = typename decltype(tag)::type;
        if constexpr (CreepStepModel<M>) {
            f(world.ball_table<M>(), false);
            f(world.wall_table<M>(), true);
        }
    });
}

// Calls f(model index, table) for the ball table of every model whose bond failures the solver locates
// (LocatesBondFailure), in model-list order. The World installs no bonds with walls.
template <class F>
void for_each_bond_table(World& world, F&& f) {
    for_each_model<ModelList>([&](auto index, auto tag) {
        using M = typename decltype(tag)::type;
        if constexpr (LocatesBondFailure<M>) f(index(), world.ball_table<M>());
    });
}

template <class Table>
using ModelOf = typename std::remove_reference_t<Table>::ModelType;

// Calls f(table) for the ball table, then the wall table, of every model, in model-list order. Every
// model must have the trial-step hook: a path-dependent law left out would remember the solver's path.
template <class F>
void for_each_trial_table(World& world, F&& f) {
    for_each_model<ModelList>([&](auto, auto tag) {
        using M = typename decltype(tag)::type;
        static_assert(TrialStepModel<M>, "a contact model must have begin_creep_step/end_creep_step (contact_model.hpp)");
        f(world.ball_table<M>());
        f(world.wall_table<M>());
    });
}

// Calls f(table) for the tables whose trial-step hooks a solve of `mode` uses: every model's in a
// creep step (ReturnMapping); in a load change or cascade only the viscous models' (friction follows
// the solve's path there).
template <class F>
void for_each_table_in_step(World& world, TrialStep mode, F&& f) {
    if (mode == TrialStep::ReturnMapping) for_each_trial_table(world, f);
    else if (mode == TrialStep::Cascade) for_each_creep_table(world, [&](auto& t, bool) { f(t); });
}

}  // namespace

void begin_creep_step(World& world, double h, TrialStep mode) {
    CREEPDEM_ASSERT(mode != TrialStep::None);
    for_each_table_in_step(world, mode, [&](auto& t) {
        using M = ModelOf<decltype(t)>;
        for (std::size_t k = 0; k < t.size(); ++k) begin_creep_step_of<M>(t.state[k], t.cold[k], h);
    });
    world.set_trial_step(mode);
}

void end_creep_step(World& world) {
    for_each_table_in_step(world, world.trial_step(), [&](auto& t) {
        using M = ModelOf<decltype(t)>;
        for (std::size_t k = 0; k < t.size(); ++k) end_creep_step_of<M>(t.state[k], t.cold[k]);
    });
    world.set_trial_step(TrialStep::None);
}

FireResult creep_step(World& world, double h, const FireSettings& fire, std::optional<FirePlaten> platen,
                      const FireStart* start, TrialStep mode) {
    begin_creep_step(world, h, mode);
    const FireResult r = fire_relax(world, fire, platen, start);
    if (r.converged) end_creep_step(world);
    else world.set_trial_step(TrialStep::None);  // the caller restores the committed state or stops
    return r;
}

AssemblyPositions assembly_positions(const World& world, std::uint32_t platen_wall) {
    const ParticleStore& p = world.particles();
    return {p.x, p.y, p.theta, world.walls()[platen_wall].p0.y};
}

std::optional<FireStart> predicted_move(const AssemblyPositions& from, const AssemblyPositions& to, double factor) {
    const std::size_t n = to.x.size();
    if (from.x.size() != n || !std::isfinite(factor)) return std::nullopt;
    FireStart s;
    s.dx.resize(n);
    s.dy.resize(n);
    s.dtheta.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        s.dx[i] = factor * (to.x[i] - from.x[i]);
        s.dy[i] = factor * (to.y[i] - from.y[i]);
        s.dtheta[i] = factor * (to.theta[i] - from.theta[i]);
    }
    s.platen_dy = factor * (to.platen_y - from.platen_y);
    return s;
}

std::size_t drop_escaped_grains(FireStart& s) {
    // Copied, a pair that had spun apart by centimetres came back as a bond stretched by them, whose
    // force overflowed FIRE's global sums within 8 cycles (the paper's specimen, 0.45 mm, seed 3, at
    // its second load: 58 grains had left it in the first).
    const std::size_t n = s.dx.size();
    if (n == 0) return 0;
    std::vector<double> moves(n);
    for (std::size_t i = 0; i < n; ++i) moves[i] = std::hypot(s.dx[i], s.dy[i]);
    std::vector<double> sorted = moves;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(n / 2), sorted.end());
    const double limit = 10.0 * std::max(std::abs(s.platen_dy), sorted[n / 2]);
    std::size_t dropped = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!(moves[i] <= limit)) {
            s.dx[i] = s.dy[i] = s.dtheta[i] = 0.0;
            ++dropped;
        }
    }
    return dropped;
}

double shortest_viscous_time(World& world) {
    double tau = std::numeric_limits<double>::infinity();
    for_each_creep_table(world, [&](auto& t, bool) {
        for (const auto& s : t.state) tau = std::min(tau, ModelOf<decltype(t)>::shortest_viscous_time(s));
    });
    return tau;
}

double wave_transit_time(const World& world, double height, double volume) {
    double mass = 0.0;
    for (double inv_mass : world.particles().inv_mass)
        if (inv_mass > 0.0) mass += 1.0 / inv_mass;
    const double modulus = world.affine_p_wave_modulus(volume);
    if (!(modulus > 0.0) || !(mass > 0.0)) return std::numeric_limits<double>::infinity();  // no wave crosses
    return height / std::sqrt(modulus / (mass / volume));  // t = H / c_p, c_p = sqrt(M / rho)
}

std::vector<ViscousSample> viscous_displacements(World& world) {
    std::vector<ViscousSample> out;
    for_each_creep_table(world, [&](auto& t, bool wall) {
        using M = ModelOf<decltype(t)>;
        for (std::size_t k = 0; k < t.size(); ++k)
            if (M::creeps(t.state[k])) out.push_back({t.pair[k].i, t.pair[k].j, wall, M::viscous_displacement(t.state[k])});
    });
    return out;
}

double viscous_rate_indicator(const std::vector<ViscousSample>& a, const std::vector<ViscousSample>& b,
                              const std::vector<ViscousSample>& c, double h_previous, double h, double floor) {
    // The lists are sorted by (table, pair): walk them together and use the contacts found in all three.
    auto key = [](const ViscousSample& s) { return std::tuple(s.with_wall, s.i, s.j); };
    double max_diff = 0.0, max_rate = 0.0, max_displacement = 0.0;
    std::size_t ia = 0, ib = 0;
    for (const ViscousSample& sc : c) {
        while (ib < b.size() && key(b[ib]) < key(sc)) ++ib;
        while (ia < a.size() && key(a[ia]) < key(sc)) ++ia;
        if (ib == b.size() || key(b[ib]) != key(sc)) continue;
        const double r_new = (sc.viscous - b[ib].viscous) / h;
        max_rate = std::max(max_rate, std::abs(r_new));
        max_displacement = std::max(max_displacement, std::abs(sc.viscous));
        if (ia == a.size() || key(a[ia]) != key(sc)) continue;
        const double r_old = (b[ib].viscous - a[ia].viscous) / h_previous;
        max_diff = std::max(max_diff, std::abs(r_new - r_old));
    }
    const double scale = std::max(max_rate, floor * max_displacement / h);
    return scale > 0.0 ? max_diff / scale : 0.0;
}

std::vector<BondRatio> bond_ratios(World& world) {
    std::vector<BondRatio> out;
    for_each_bond_table(world, [&](std::size_t model, auto& t) {
        using M = ModelOf<decltype(t)>;
        for (std::size_t k = 0; k < t.size(); ++k)
            if (M::bond_intact(t.state[k])) out.push_back({t.pair[k].i, t.pair[k].j, false, model, k, M::failure_ratio(t.state[k])});
    });
    return out;
}

namespace {

// Walks `after` with the matching entry of `before` (both sorted by table and pair), calling
// f(after entry, ratio before or NaN when the bond is new).
template <class F>
void for_each_bond_pair(const std::vector<BondRatio>& before, const std::vector<BondRatio>& after, F&& f) {
    auto key = [](const BondRatio& b) { return std::tuple(b.model, b.with_wall, b.i, b.j); };
    std::size_t ib = 0;
    for (const BondRatio& a : after) {
        while (ib < before.size() && key(before[ib]) < key(a)) ++ib;
        const bool found = ib < before.size() && key(before[ib]) == key(a);
        f(a, found ? before[ib].ratio : std::numeric_limits<double>::quiet_NaN());
    }
}

}  // namespace

BondEventEstimate estimate_bond_events(const std::vector<BondRatio>& before, const std::vector<BondRatio>& after, double h) {
    BondEventEstimate e;
    for_each_bond_pair(before, after, [&](const BondRatio& a, double s0) {
        if (a.ratio >= 1.0) {
            // Linear in time from s0 (< 1: it did not break before the step) to a.ratio.
            const double frac = std::isfinite(s0) && s0 < 1.0 ? (1.0 - s0) / (a.ratio - s0) : 0.0;
            e.first_crossing = std::min(e.first_crossing, frac * h);
        } else if (std::isfinite(s0) && a.ratio > s0 && h > 0.0) {
            const double rate = (a.ratio - s0) / h;
            e.time_to_failure = std::min(e.time_to_failure, (1.0 - a.ratio) / rate);
        }
    });
    return e;
}

StepEventVerdict judge_step_events(const BondEventEstimate& bonds, bool broke_in_solve, double h, double t_event) {
    using Kind = StepEventVerdict::Kind;
    if (bonds.first_crossing <= h) {
        // Crossed at first_crossing (secant in time): taken at the step's end when that is within t_event.
        if (h - bonds.first_crossing > t_event) return {Kind::Retry, bonds.first_crossing + 0.5 * t_event};
        return {Kind::Event};
    }
    if (broke_in_solve || bonds.time_to_failure <= t_event) return {Kind::Event};
    return {Kind::Accept};
}

std::vector<BondRatio> due_bonds(const std::vector<BondRatio>& before, const std::vector<BondRatio>& after, double h,
                                 double t_event) {
    std::vector<BondRatio> due;
    for_each_bond_pair(before, after, [&](const BondRatio& a, double s0) {
        if (a.ratio >= 1.0 || (std::isfinite(s0) && a.ratio > s0 && h > 0.0 && (1.0 - a.ratio) * h / (a.ratio - s0) <= t_event))
            due.push_back(a);
    });
    return due;
}

std::size_t break_bonds_due(World& world, const std::vector<BondRatio>& before, const std::vector<BondRatio>& after,
                            double h, double t_event) {
    const std::vector<BondRatio> due = due_bonds(before, after, h, t_event);
    for (const BondRatio& a : due) {
        for_each_bond_table(world, [&](std::size_t model, auto& t) {
            if (model == a.model) force_break_of<ModelOf<decltype(t)>>(t.state[a.index], t.cold[a.index]);
        });
    }
    world.log_pending_cracks();
    return due.size();
}

}  // namespace creepdem
