#include "record/world_snapshot.hpp"

#include <cmath>

#include "io/vtk_writer.hpp"

namespace creepdem {

std::vector<std::string> world_history_columns(const World& world) {
    std::vector<std::string> c = {"step", "time", "timestep", "kinetic_energy", "strain_energy",
                                  "potential_energy", "friction_dissipated", "viscous_dissipated",
                                  "damping_dissipated", "boundary_work", "energy_balance", "contacts",
                                  "unbalanced_ratio"};
    for (const auto& w : world.walls()) {
        c.push_back("wall_" + w.name + "_fx");
        c.push_back("wall_" + w.name + "_fy");
    }
    return c;
}

void append_world_history(const World& world, std::vector<double>& row) {
    const EnergyBalance e = world.energy();
    row.insert(row.end(), {static_cast<double>(world.step_count()), world.time(), world.current_timestep(),
                           e.kinetic, e.strain, e.potential, e.friction, e.viscous, e.local_damping,
                           e.boundary_work, e.total(), static_cast<double>(world.active_contact_count()),
                           world.unbalanced_force_ratio()});
    for (const auto& w : world.walls()) {
        row.push_back(w.force.x);
        row.push_back(w.force.y);
    }
}

SnapshotFiles write_world_vtk(const World& world, const std::filesystem::path& dir, std::size_t index,
                              std::span<const double> x_ref, std::span<const double> y_ref) {
    const ParticleStore& p = world.particles();
    SnapshotFiles files{vtk_snapshot_name("particles", index), vtk_snapshot_name("contacts", index),
                        vtk_snapshot_name("walls", index), vtk_snapshot_name("cracks", index)};
    // The resultant of the contact forces on each grain, summed over the contacts below in their
    // fixed order (the particles' contact_force).
    std::vector<double> grain_fx(p.size(), 0.0), grain_fy(p.size(), 0.0);
    {
        std::vector<double> x0, y0, x1, y1, fn, fs, nx, ny, fx, fy, ratio, moment;
        std::vector<std::int32_t> model, wall, bond;
        world.for_each_contact([&](const ContactView& c) {
            // The force on body 2 (engine/world.hpp ContactView): fn n + fs t; body 1 gets its opposite.
            const double gx = c.fn * c.nx - c.fs * c.ny, gy = c.fn * c.ny + c.fs * c.nx;
            fx.push_back(gx);
            fy.push_back(gy);
            if (c.with_wall) {  // the grain is body 2 of a grain-wall contact (normal from the wall)
                grain_fx[c.i] += gx, grain_fy[c.i] += gy;
            } else {
                grain_fx[c.j] += gx, grain_fy[c.j] += gy;
                grain_fx[c.i] -= gx, grain_fy[c.i] -= gy;
            }
            bond.push_back(static_cast<std::int32_t>(c.bond));
            ratio.push_back(c.failure_ratio);
            moment.push_back(c.bond_moment);
            nx.push_back(c.nx);
            ny.push_back(c.ny);
            x1.push_back(p.x[c.with_wall ? c.i : c.j]);
            y1.push_back(p.y[c.with_wall ? c.i : c.j]);
            x0.push_back(c.with_wall ? c.cx : p.x[c.i]);
            y0.push_back(c.with_wall ? c.cy : p.y[c.i]);
            fn.push_back(c.fn);
            fs.push_back(c.fs);
            model.push_back(static_cast<std::int32_t>(c.model));
            wall.push_back(c.with_wall ? 1 : 0);
        }, World::ContactsShown::loaded_and_bonds);  // frame 0 shows the bonded network before any force
        LineSnapshot snap{x0, y0, x1, y1, {}, {}};
        snap.fields.push_back({"normal_force", 1, fn});
        snap.fields.push_back({"shear_force", 1, fs});
        snap.fields.push_back(vtk_vector_field("force", fx, fy));
        snap.fields.push_back(vtk_vector_field("normal", nx, ny));
        snap.fields.push_back({"model", 1, model});
        snap.fields.push_back({"with_wall", 1, wall});
        snap.fields.push_back({"bond_state", 1, bond});
        snap.fields.push_back({"failure_ratio", 1, ratio});
        snap.fields.push_back({"bond_moment", 1, moment});
        // The lookup table of `model`: the name of each model-list entry, in its order.
        VtkStringArray names{"model_names", {}};
        for_each_model<ModelList>([&](auto, auto m) { names.values.emplace_back(decltype(m)::type::name); });
        snap.field_data.push_back(std::move(names));
        write_lines_vtp(dir / files.contacts, snap);
    }
    {
        std::vector<std::int32_t> group(p.group.begin(), p.group.end()), id(p.id.begin(), p.id.end());
        std::vector<double> ux(p.size(), 0.0), uy(p.size(), 0.0);
        if (x_ref.size() == p.size() && y_ref.size() == p.size()) {
            for (std::size_t i = 0; i < p.size(); ++i) {
                ux[i] = p.x[i] - x_ref[i];
                uy[i] = p.y[i] - y_ref[i];
            }
        }
        ParticleSnapshot snap{p.x, p.y, {}, {}};
        snap.fields.push_back({"radius", 1, p.radius});
        snap.fields.push_back(vtk_vector_field("displacement", ux, uy));
        snap.fields.push_back(vtk_vector_field("contact_force", grain_fx, grain_fy));
        snap.fields.push_back(vtk_vector_field("velocity", p.vx, p.vy));
        snap.fields.push_back({"angular_velocity", 1, p.omega});
        snap.fields.push_back({"group", 1, group});
        snap.fields.push_back({"id", 1, id});
        write_particles_vtp(dir / files.particles, snap);
    }
    {
        std::vector<double> x0, y0, x1, y1, fx, fy;
        for (const auto& w : world.walls()) {
            x0.push_back(w.p0.x);
            y0.push_back(w.p0.y);
            x1.push_back(w.p1.x);
            y1.push_back(w.p1.y);
            fx.push_back(w.force.x);
            fy.push_back(w.force.y);
        }
        LineSnapshot snap{x0, y0, x1, y1, {}, {}};
        snap.fields.push_back(vtk_vector_field("force", fx, fy));
        write_lines_vtp(dir / files.walls, snap);
    }
    {
        // Every crack so far, one point each at its contact point (a ParaView time series shows them
        // accumulate): type 1 = tension, 2 = shear (engine/crack.hpp).
        const auto& cracks = world.cracks();
        std::vector<double> x, y, time, step, angle, length, stress, strength, normal_stress;
        std::vector<std::int32_t> type;
        for (const Crack& c : cracks) {
            x.push_back(c.x);
            y.push_back(c.y);
            time.push_back(c.time);
            step.push_back(static_cast<double>(c.step));
            angle.push_back(c.angle_deg);
            length.push_back(c.length);
            stress.push_back(c.stress);
            strength.push_back(c.strength);
            normal_stress.push_back(c.normal_stress);
            type.push_back(static_cast<std::int32_t>(c.type));
        }
        ParticleSnapshot snap{x, y, {}, {}};
        snap.fields.push_back({"type", 1, type});
        snap.fields.push_back({"time", 1, time});
        snap.fields.push_back({"step", 1, step});
        snap.fields.push_back({"angle_deg", 1, angle});
        snap.fields.push_back({"length", 1, length});
        snap.fields.push_back({"stress", 1, stress});
        snap.fields.push_back({"strength", 1, strength});
        snap.fields.push_back({"normal_stress", 1, normal_stress});  // tension > 0: the second classification
        write_particles_vtp(dir / files.cracks, snap);
    }
    return files;
}

}  // namespace creepdem
