#include "engine/fire.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "engine/deterministic_sum.hpp"
#include "engine/servo.hpp"

namespace creepdem {

namespace {

// The six global sums of one FIRE cycle, over fixed blocks in order (deterministic_sum.hpp).
constexpr double kPlatenRelaxation = 0.5;  // servo alpha: fraction of the platen's force error removed per cycle

struct PowerSums {
    double power = 0.0;  // F.v + M.omega [W]
    double v2 = 0.0, f2 = 0.0, w2 = 0.0, m2 = 0.0;
    double unbalanced = 0.0;  // sum of |F| + |M|/R over free grains [N]
    double free = 0.0;        // number of free grains
};

// The World's contacts have seen the positions before its last move, not the move itself (the next
// cycle computes its increments from the velocity that made it): undo the move and stop everything,
// so that positions, velocities and contact states agree at rest.
void step_back_and_stop(World& world, double dt) {
    ParticleStore& p = world.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.x[i] -= dt * p.vx[i];
        p.y[i] -= dt * p.vy[i];
        p.theta[i] -= dt * p.omega[i];
        p.vx[i] = p.vy[i] = p.omega[i] = 0.0;
    }
    for (Wall& w : world.walls()) {
        const Vec2 back = -dt * w.velocity;
        w.p0 = w.p0 + back;
        w.p1 = w.p1 + back;
        w.displacement = w.displacement + back;
        w.velocity = {0.0, 0.0};
    }
    world.invalidate_contacts();
}

}  // namespace

FireResult fire_relax(World& world, const FireSettings& s, std::optional<FirePlaten> platen, const FireStart* start) {
    ParticleStore& p = world.particles();
    const std::size_t n = p.size();
    const double saved_damping = world.settings().local_damping;
    const double saved_timestep = world.settings().timestep;
    const double saved_time = world.time();
    step_back_and_stop(world, world.current_timestep());
    world.set_local_damping(0.0);
    world.set_fixed_timestep(0.0);
    const double dt_max = world.timestep();  // automatic estimate (searches contacts if needed)
    // Density scaling: m_i = k_i dt_c^2 puts every grain's critical step at dt_c (World::estimate_timestep).
    std::vector<double> saved_inv_mass, saved_inv_inertia;
    if (s.density_scaling) {
        saved_inv_mass = p.inv_mass;
        saved_inv_inertia = p.inv_inertia;
        std::vector<double> k_tran, k_rot;
        world.grain_stiffness(k_tran, k_rot);
        const double dt_c2 = world.critical_timestep() * world.critical_timestep();
        for (std::size_t i = 0; i < n; ++i) {
            if (p.inv_mass[i] == 0.0) continue;
            if (k_tran[i] > 0.0) p.inv_mass[i] = std::max(p.inv_mass[i], 1.0 / (k_tran[i] * dt_c2));
            if (k_rot[i] > 0.0) p.inv_inertia[i] = std::max(p.inv_inertia[i], 1.0 / (k_rot[i] * dt_c2));
        }
    }
    const double dt_min = s.dt_min_fraction * dt_max;
    const double platen_tolerance = s.platen_tolerance >= 0.0 ? s.platen_tolerance : s.tolerance;
    double dt = dt_max, alpha = s.alpha_start, last_dt = dt_max;
    int positive = 0;

    double wall_stiffness = 0.0, wall_v = 0.0, wall_f = 0.0;
    // The platen's contact stiffness (servo gain); with no contact yet, that of one grain at dt_max.
    auto platen_stiffness = [&] {
        const double kw = world.wall_stiffness(platen->wall, World::WallContacts::all);
        return kw > 0.0 ? kw : 1.0 / (*std::min_element(p.inv_mass.begin(), p.inv_mass.end()) * dt_max * dt_max + 1e-300);
    };
    if (platen) {
        CREEPDEM_ASSERT(platen->wall < world.walls().size());
        wall_stiffness = platen_stiffness();
        world.walls()[platen->wall].velocity = {0.0, 0.0};
    }
    // Side walls (a confining stress): the platen's servo in x, each with its own contact stiffness.
    const std::size_t sides = platen ? platen->side_walls.size() : 0;
    std::vector<double> side_stiffness(sides), side_f(sides);
    auto side_wall_stiffness = [&](std::size_t k) {
        const double kw = world.wall_stiffness(platen->side_walls[k].wall, World::WallContacts::all);
        return kw > 0.0 ? kw : wall_stiffness;
    };
    for (std::size_t k = 0; k < sides; ++k) {
        CREEPDEM_ASSERT(platen->side_walls[k].wall < world.walls().size());
        side_stiffness[k] = side_wall_stiffness(k);
        world.walls()[platen->side_walls[k].wall].velocity = {0.0, 0.0};
    }
    const double r_min = n ? *std::min_element(p.radius.begin(), p.radius.end()) : 0.0;
    double correction = 0.0;
    const std::size_t blocks = (n + kSumBlock - 1) / kSumBlock;
    std::vector<PowerSums> partial(blocks);

    auto platen_error = [&] {
        if (!platen) return 0.0;
        const double f = world.walls()[platen->wall].force.y + platen->applied_force_y;
        double e = platen->applied_force_y != 0.0 ? std::abs(f / platen->applied_force_y) : std::abs(f);
        for (const FireSideWall& side : platen->side_walls) {
            const double fs = world.walls()[side.wall].force.x + side.applied_force_x;
            e = std::max(e, side.applied_force_x != 0.0 ? std::abs(fs / side.applied_force_x) : std::abs(fs));
        }
        return e;
    };

    // An imposed move (the predictor, then the coarse axial corrections) is made inside one cycle:
    // before it the bodies jump by d and get the extra velocity d/dt, so that the cycle's contact
    // increments (v dt) include d and its forces see the moved geometry; after it the extra velocity
    // and the integrator's second copy of d are taken back out. The grains keep their dynamics.
    FireStart move;
    bool has_move = false;
    if (start) {
        CREEPDEM_ASSERT(start->dx.size() == n && start->dy.size() == n && start->dtheta.size() == n);
        move = *start;
        has_move = true;
    }
    auto shift_wall = [&](std::uint32_t wall, double dy) {
        Wall& w = world.walls()[wall];
        w.p0.y += dy;
        w.p1.y += dy;
        w.displacement.y += dy;
    };
    auto shift_platen = [&](double dy) { shift_wall(platen->wall, dy); };
    auto impose_before = [&] {
        for (std::size_t i = 0; i < n; ++i) {
            if (p.inv_mass[i] == 0.0) continue;
            p.x[i] += move.dx[i];
            p.y[i] += move.dy[i];
            p.theta[i] += move.dtheta[i];
            p.vx[i] += move.dx[i] / dt;
            p.vy[i] += move.dy[i] / dt;
            p.omega[i] += move.dtheta[i] / dt;
        }
        if (platen) {
            shift_platen(move.platen_dy);
            world.walls()[platen->wall].velocity.y += move.platen_dy / dt;
        }
        for (const FireWallMove& m : move.wall_moves) {
            shift_wall(m.wall, m.dy);
            world.walls()[m.wall].velocity.y += m.dy / dt;
        }
        world.invalidate_contacts();
    };
    auto impose_after = [&](double dt_cycle) {
        for (std::size_t i = 0; i < n; ++i) {
            if (p.inv_mass[i] == 0.0) continue;
            const double ux = move.dx[i] / dt_cycle, uy = move.dy[i] / dt_cycle, uw = move.dtheta[i] / dt_cycle;
            p.vx[i] -= ux;
            p.vy[i] -= uy;
            p.omega[i] -= uw;
            p.x[i] -= move.dx[i];
            p.y[i] -= move.dy[i];
            p.theta[i] -= move.dtheta[i];
        }
        if (platen) shift_platen(-move.platen_dy);
        for (const FireWallMove& m : move.wall_moves) {  // the cycle moved it a second time
            shift_wall(m.wall, -m.dy);
            world.walls()[m.wall].velocity.y -= m.dy / dt_cycle;
        }
    };
    // Coarse axial correction: the platen servo removes its force error only as fast as the slowest
    // (axial) mode of the specimen relaxes, several transit times per e-fold. Every coarse_interval
    // cycles the error err is instead removed at once from that mode: a uniform axial strain
    // increment, platen move err/K_axial and every grain moved in proportion to its height above the base.
    // It is also made at once when a check finds the grains settled (ratio within the tolerance) with
    // the platen's error still above its own: what is left is then the axial mode, which the servo
    // alone removes no faster than before. Traced on the small specimen's creep steps: the grains
    // settled within ~50 cycles while the platen's error stood at 2-3e-6 until the periodic correction
    // at ~150 (the paper's specimen: ~350); corrected when settled, the steps took ~30 % fewer cycles.
    const bool coarse = platen && platen->axial_stiffness > 0.0 && platen->coarse_interval > 0;
    bool settled_with_platen_error = false;
    std::uint64_t last_coarse = 0;

    FireResult r;
    while (r.cycles < s.max_cycles) {
        bool coarse_stop = false;
        world.set_fixed_timestep(dt);
        if (has_move) impose_before();
        try {
            world.step();  // F(x): v += dt F/m, x += dt v (walls move with their velocity)
        } catch (const BlowUpError& e) {
            // The World's own message blames the explicit timestep, which a solve does not use.
            throw BlowUpError(
                fmt::format("the equilibrium solve (FIRE) diverged after {} cycles: particle {} has a non-finite "
                            "velocity. A solve takes its own steps, at most the automatic timestep estimate {:g} s "
                            "([simulation] timestep does not apply to it); it diverges when the assembly moves "
                            "too far within a solve (a collapse, or a grain flung out of a breaking cluster). "
                            "Check the load against the specimen's strength; if it persists, lower "
                            "[simulation] timestep_safety",
                            r.cycles, e.particle(), dt_max),
                e.particle());
        }
        world.set_time(saved_time);  // the clock stands still in a solve: cracks logged in it carry this time
        ++r.cycles;
        if (has_move) {
            impose_after(dt);
            has_move = false;
        }
        if (platen) {
            // Servo (engine/servo.hpp with alpha = 0.5): the platen removes half its force error
            // per cycle, v = alpha err/(k_w dt). Measured: as a FIRE degree of freedom with a mass,
            // the platen's slow mode kept P = F.v flipping sign and took 4-8x more cycles.
            const Wall& w = world.walls()[platen->wall];
            wall_f = w.force.y + platen->applied_force_y;
            for (std::size_t k = 0; k < sides; ++k)
                side_f[k] = world.walls()[platen->side_walls[k].wall].force.x + platen->side_walls[k].applied_force_x;
        }
        // Net force and moment of each grain: those the World's cycle gathered (contacts + gravity;
        // no damping in a solve, so they made the velocity change dv = dt F/m).
#pragma omp parallel for num_threads(world.threads()) schedule(static) if (blocks > 1)
        for (std::size_t b = 0; b < blocks; ++b) {
            PowerSums ps;
            const std::size_t end = std::min(n, (b + 1) * kSumBlock);
            for (std::size_t i = b * kSumBlock; i < end; ++i) {
                if (p.inv_mass[i] == 0.0) continue;
                const double fx = p.fx[i], fy = p.fy[i], mz = p.moment[i];
                ps.power += fx * p.vx[i] + fy * p.vy[i] + mz * p.omega[i];
                ps.v2 += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
                ps.f2 += fx * fx + fy * fy;
                ps.w2 += p.omega[i] * p.omega[i];
                ps.m2 += mz * mz;
                ps.unbalanced += std::sqrt(fx * fx + fy * fy) + std::abs(mz) / p.radius[i];
                ps.free += 1.0;
            }
            partial[b] = ps;
        }
        PowerSums t;
        for (const PowerSums& ps : partial) {
            t.power += ps.power;
            t.v2 += ps.v2;
            t.f2 += ps.f2;
            t.w2 += ps.w2;
            t.m2 += ps.m2;
            t.unbalanced += ps.unbalanced;
            t.free += ps.free;
        }

        // Mixing (Bitzek 2006 step F2, c = a |v|/|F| per family of degrees of freedom) while the power
        // is positive, else a restart (v = 0). The World computes the next contact increments from the
        // velocity that made the last move (du = v dt), so the move is redone with the velocity FIRE
        // keeps and the next cycle's dt: x += dt_next v_new - dt v_raw. FIRE's update is then semi-implicit Euler with the mixing
        // before the position update (FIRE 2.0 order), and a restart steps back to the last position.
        // Without this the contact increments drift from the positions (bonds remember a path).
        const bool uphill = !(t.power > 0.0);
        const double ct = !uphill && t.f2 > 0.0 ? alpha * std::sqrt(t.v2 / t.f2) : 0.0;
        const double cr = !uphill && t.m2 > 0.0 ? alpha * std::sqrt(t.w2 / t.m2) : 0.0;
        const double keep = uphill ? 0.0 : 1.0 - alpha;
        // dt of the next cycle first: the World will take the next increments as v dt_next, so the
        // move is made with it.
        const double dt_step = dt;
        if (!uphill) {
            if (++positive > s.n_min) {
                dt = std::min(dt * s.f_inc, dt_max);
                alpha *= s.f_alpha;
            }
        } else {
            dt = std::max(dt * s.f_dec, dt_min);
            alpha = s.alpha_start;
            positive = 0;
        }
        last_dt = dt;
        if (platen) {
            wall_v = servo_law_velocity(kPlatenRelaxation, 1.0, wall_f, wall_stiffness, dt);  // moves dt wall_v in the next cycle
            world.walls()[platen->wall].velocity = {0.0, wall_v};
            for (std::size_t k = 0; k < sides; ++k) {
                const double v = servo_law_velocity(kPlatenRelaxation, 1.0, side_f[k], side_stiffness[k], dt);
                world.walls()[platen->side_walls[k].wall].velocity = {v, 0.0};
            }
        }
        if (coarse && (r.cycles - last_coarse >= platen->coarse_interval || settled_with_platen_error)) {
            settled_with_platen_error = false;
            last_coarse = r.cycles;
            const double base = world.walls()[platen->base_wall].p0.y;
            const double height = world.walls()[platen->wall].p0.y - base;
            const double lift = platen->coarse_gain * wall_f / platen->axial_stiffness;  // err > 0: pushed too hard, lift
            move.dx.assign(n, 0.0);
            move.dtheta.assign(n, 0.0);
            move.dy.resize(n);
            for (std::size_t i = 0; i < n; ++i) move.dy[i] = lift * (p.y[i] - base) / height;
            move.platen_dy = lift;
            has_move = true;
            coarse_stop = true;  // and a restart: measured, the grains' old momentum fought the move (3x fewer cycles)
        }
        const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(n);
        double moved = 0.0;
#pragma omp parallel for num_threads(world.threads()) schedule(static) if (count > 4096) reduction(max : moved)
        for (std::ptrdiff_t i = 0; i < count; ++i) {
            if (p.inv_mass[i] == 0.0) continue;
            const double fx = p.fx[i], fy = p.fy[i], mz = p.moment[i];  // those of the power sums
            const double vx = keep * p.vx[i] + ct * fx, vy = keep * p.vy[i] + ct * fy, w = keep * p.omega[i] + cr * mz;
            const double dx = dt * vx - dt_step * p.vx[i], dy = dt * vy - dt_step * p.vy[i];
            p.x[i] += dx;
            p.y[i] += dy;
            p.theta[i] += dt * w - dt_step * p.omega[i];
            p.vx[i] = vx;
            p.vy[i] = vy;
            p.omega[i] = w;
            moved = std::max(moved, std::abs(dx) + std::abs(dy));
        }
        if (coarse_stop) {  // a FIRE restart with the move: the grains stop where they are
            for (std::size_t i = 0; i < n; ++i) {
                if (p.inv_mass[i] == 0.0) continue;
                p.x[i] -= dt * p.vx[i];
                p.y[i] -= dt * p.vy[i];
                p.theta[i] -= dt * p.omega[i];
                p.vx[i] = p.vy[i] = p.omega[i] = 0.0;
            }
            alpha = s.alpha_start;
            positive = 0;
        }
        // The World's search bookkeeping does not see these corrections: search again once they could
        // add up to a tenth of the smallest radius (the skin is 0.2 R_min by default).
        correction += moved;
        if (correction > 0.1 * r_min) {
            world.invalidate_contacts();
            correction = 0.0;
        }
        if (r.cycles % s.check_every == 0) {
            if (platen) wall_stiffness = platen_stiffness();
            for (std::size_t k = 0; k < sides; ++k) side_stiffness[k] = side_wall_stiffness(k);
            const double mean_contact = world.mean_contact_force();
            const double mean_unbalanced = t.free > 0.0 ? t.unbalanced / t.free : 0.0;
            r.ratio = mean_contact > 0.0 ? mean_unbalanced / mean_contact : (mean_unbalanced > 0.0 ? 1.0 : 0.0);
            r.platen_error = platen_error();
            if (r.ratio <= s.tolerance && r.platen_error <= platen_tolerance) {
                r.converged = true;
                break;
            }
            settled_with_platen_error = coarse && platen->coarse_when_settled && r.ratio <= s.tolerance;  // corrected next cycle
            if (platen && world.walls()[platen->wall].p0.y < platen->collapse_y) {
                r.collapsed = true;
                break;
            }
        }
    }
    step_back_and_stop(world, last_dt);  // the state the last check saw
    if (s.density_scaling) {
        p.inv_mass = std::move(saved_inv_mass);
        p.inv_inertia = std::move(saved_inv_inertia);
    }
    world.set_local_damping(saved_damping);
    world.set_fixed_timestep(saved_timestep);
    world.set_time(saved_time);
    return r;
}

}  // namespace creepdem
