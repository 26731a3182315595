#include "protocols/rock_setup.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include <fmt/format.h>

#include "core/archive.hpp"
#include "core/error.hpp"
#include "protocols/flaws.hpp"

namespace creepdem {

namespace {
double mean_x(const ParticleStore& p, const std::vector<std::uint32_t>& index) {
    double s = 0.0;
    for (std::uint32_t i : index) s += p.x[i];
    return index.empty() ? 0.0 : s / static_cast<double>(index.size());
}

}  // namespace

RockWorld make_rock_world(const Scenario& sc, const Specimen& sp, double viscosity_divisor, bool side_walls) {
    if (std::abs(sp.thickness - sc.world.thickness) > 1e-12 * sp.thickness) {
        throw KeyedInputError("simulation.thickness", fmt::format("{:g} m but the specimen {} was made with {:g} m",
                                                                  sc.world.thickness, sc.specimen->file.string(), sp.thickness));
    }
    RockWorld rock(sc.world);
    World& world = rock.world;
    add_specimen_to_world(sp, world);
    world.sort_particles_spatially();
    for (std::size_t k = 0; k < sc.flaws.size(); ++k) {  // a flaw must lie inside the specimen
        const auto [a, b] = flaw_ends(sc.flaws[k]);
        for (const Vec2 e : {a, b}) {
            if (e.x <= sp.x_min || e.x >= sp.x_max || e.y <= sp.y_min || e.y >= sp.y_max) {
                throw KeyedInputError(fmt::format("flaws.{}.centre", k),
                                      fmt::format("flaw {}: the end ({:g}, {:g}) m lies outside the specimen "
                                                  "[{:g}, {:g}] x [{:g}, {:g}] m",
                                                  k + 1, e.x, e.y, sp.x_min, sp.x_max, sp.y_min, sp.y_max));
            }
        }
    }
    rock.flaw_removed_grains = remove_slot_grains(world, sc.flaws);  // open flaws: before any contact exists
    const double margin = sp.width();  // platens wider than the specimen: it bulges sideways
    rock.bottom = world.add_wall({"bottom", {sp.x_min - margin, sp.y_min}, {sp.x_max + margin, sp.y_min}, {}, {}, {}, 0.0});
    rock.top = world.add_wall({"top", {sp.x_max + margin, sp.y_max}, {sp.x_min - margin, sp.y_max}, {}, {}, {}, 0.0});
    world.set_default_models(sc.ball_ball, sc.ball_wall);

    // Burger's Bonded Model (Xia et al. 2021, Sect. 2.1, Fig. 2): grains split into two groups by radius
    // (group 1: R < creep_group_radius, group 2: R >= it); contacts touching the creep group get the
    // creep (Burgers) model, all other contacts within the bond gap get the parallel bond.
    ParticleStore& p = world.particles();
    World::PairFilter is_creep_pair;
    const BondingDef* b = sc.bonding ? &*sc.bonding : nullptr;
    if (b && b->creep) {
        for (std::uint32_t i = 0; i < p.size(); ++i) {
            p.group[i] = p.radius[i] >= b->creep_group_radius ? 2u : 1u;
            if (p.group[i] == 2u) ++rock.group2_grains;
        }
        const bool both = b->creep_rule == "both";
        is_creep_pair = [both](const ParticleStore& ps, std::uint32_t i, std::uint32_t j) {
            const bool a = ps.group[i] == 2u, c = ps.group[j] == 2u;
            return both ? (a && c) : (a || c);
        };
    }
    // Model of a new ball-ball contact: the smooth joint of the first closed flaw its centre line crosses
    // (flaws.hpp), else the creep model for a creep pair, else the default.
    std::vector<ModelSpec> specs = {sc.ball_ball};
    std::size_t creep_spec = 0;
    if (is_creep_pair) {
        ModelSpec creep = *b->creep;
        if (auto* bp = std::get_if<BurgersModel::Params>(&creep)) bp->viscosity_divisor = viscosity_divisor;
        specs.push_back(creep);
        creep_spec = specs.size() - 1;
    }
    std::vector<FlawSpec> closed;
    const std::size_t first_joint = specs.size();
    for (const FlawSpec& f : sc.flaws) {
        if (f.width > 0.0) continue;
        ModelSpec joint = *sc.flaw_joint;  // the reader makes sure it exists and is a smooth joint
        std::get<SmoothJointModel::Params>(joint).joint_angle_deg = f.angle_deg;
        specs.push_back(joint);
        closed.push_back(f);
    }
    auto crossed_flaw = [closed](const ParticleStore& ps, std::uint32_t i, std::uint32_t j) {
        for (std::size_t f = 0; f < closed.size(); ++f)
            if (crosses_flaw({ps.x[i], ps.y[i]}, {ps.x[j], ps.y[j]}, closed[f])) return f;
        return closed.size();
    };
    if (specs.size() > 1) {
        world.set_contact_rule(specs, [=](const ParticleStore& ps, std::uint32_t i, std::uint32_t j) {
            if (const std::size_t f = crossed_flaw(ps, i, j); f < closed.size()) return first_joint + f;
            return is_creep_pair && is_creep_pair(ps, i, j) ? creep_spec : std::size_t{0};
        });
    }
    world.timestep();  // contact search: contacts exist (with their models) before bonds are installed
    if (b) {
        // No bond across a closed flaw, nor at a creep contact.
        rock.bonds = world.install_bonds(b->bond, b->gap_tolerance, [=](const ParticleStore& ps, std::uint32_t i, std::uint32_t j) {
            return crossed_flaw(ps, i, j) == closed.size() && !(is_creep_pair && is_creep_pair(ps, i, j));
        });
        // A bonded joint (strengths given) is bonded where the grains are within the bond gap, like the bonds.
        for (std::size_t f = 0; f < closed.size(); ++f) {
            const auto& jp = std::get<SmoothJointModel::Params>(specs[first_joint + f]);
            if (!(jp.tensile_strength > 0.0)) continue;
            world.install_bonds(specs[first_joint + f], b->gap_tolerance,
                                [=](const ParticleStore& ps, std::uint32_t i, std::uint32_t j) { return crossed_flaw(ps, i, j) == f; });
        }
    }
    rock.flaw_joint_contacts = world.ball_table<SmoothJointModel>().size();
    rock.creep_contacts = world.ball_table<BurgersModel>().size();

    double rmax = 0.0;
    for (double r : p.radius) rmax = std::max(rmax, r);
    for (std::uint32_t i = 0; i < p.size(); ++i) {
        if (p.x[i] - p.radius[i] < sp.x_min + 2.0 * rmax) rock.left.push_back(i);
        if (p.x[i] + p.radius[i] > sp.x_max - 2.0 * rmax) rock.right.push_back(i);
    }
    rock.area = sp.width() * sc.world.thickness;
    reset_gauges(rock);
    // Before the side walls: their contacts are found at the first step, as they always were (a search
    // here would move the confined tests' results by rounding).
    check_runnable(world, sc);  // a timestep that is zero, or fixed above the critical one, is refused here
    if (side_walls) add_confining_walls(rock);
    if (sp.world_state) {
        // A branch (docs/checkpoints.md "Branching"): the finished test's world over this set-up, which
        // gave the same grains in the same order, the same walls and the contact rule.
        const std::size_t walls = world.walls().size(), grains = world.particles().size();
        std::istringstream in(*sp.world_state, std::ios::binary);
        InArchive a(in);
        world.load_state(a);
        if (world.walls().size() != walls || world.particles().size() != grains) {
            throw InputError(fmt::format("[specimen] state: the state has {} grains and {} walls, this test's set-up {} and {} "
                                         "(a confining stress in one test and not in the other?)",
                                         world.particles().size(), world.walls().size(), grains, walls));
        }
        world.begin_new_test();
        reset_gauges(rock);  // strains from the state as it is
    }
    return rock;
}

void add_confining_walls(RockWorld& rock) {
    CREEPDEM_ASSERT(!rock.left_wall);
    const auto walls = rock.world.walls();
    const Wall bottom = walls[rock.bottom], top = walls[rock.top];
    const double x_min = std::min(bottom.p0.x, bottom.p1.x), x_max = std::max(bottom.p0.x, bottom.p1.x);
    const double margin = (x_max - x_min) / 3.0;  // the platens overhang the box by its width on each side
    const double left = x_min + margin, right = x_max - margin;
    const double y0 = bottom.p0.y - margin, y1 = top.p0.y + margin;
    rock.left_wall = rock.world.add_wall({"left", {left, y1}, {left, y0}, {}, {}, {}, 0.0});
    rock.right_wall = rock.world.add_wall({"right", {right, y0}, {right, y1}, {}, {}, {}, 0.0});
}

void reset_gauges(RockWorld& rock) {
    const auto walls = rock.world.walls();
    rock.h0 = walls[rock.top].p0.y - walls[rock.bottom].p0.y;
    const ParticleStore& p = rock.world.particles();
    rock.w0 = mean_x(p, rock.right) - mean_x(p, rock.left);
}

double axial_stress(const RockWorld& rock) {
    const auto walls = rock.world.walls();
    return 0.5 * (walls[rock.top].force.y + -walls[rock.bottom].force.y) / rock.area;
}

RockGauges read_gauges(const RockWorld& rock) {
    const auto walls = rock.world.walls();
    const double gap = walls[rock.top].p0.y - walls[rock.bottom].p0.y;
    const double ft = walls[rock.top].force.y, fb = -walls[rock.bottom].force.y;
    const ParticleStore& p = rock.world.particles();
    return {(rock.h0 - gap) / rock.h0, 0.5 * (ft + fb) / rock.area,
            (rock.w0 - (mean_x(p, rock.right) - mean_x(p, rock.left))) / rock.w0, ft, fb};
}

}  // namespace creepdem
