#include <algorithm>
#include <map>
#include <optional>
#include <string>

#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "core/error.hpp"
#include "engine/crack.hpp"
#include "engine/models/contact_model.hpp"
#include "engine/models/model_list.hpp"
#include "engine/world.hpp"
#include "record/world_pictures.hpp"
#include "run/run_scenario.hpp"

namespace creepdem::python {

namespace {

py::tuple as_tuple(Vec2 v) { return py::make_tuple(v.x, v.y); }

std::vector<std::string> model_names() {
    std::vector<std::string> names;
    std::apply([&](auto... m) { (names.emplace_back(decltype(m)::name), ...); }, ModelList{});
    return names;
}

// Every contact as columns (copies: contacts come and go at each search).
py::dict contact_columns(const World& w) {
    std::vector<std::uint32_t> i, j, model;
    std::vector<bool> with_wall;
    std::vector<double> nx, ny, overlap, fn, fs, cx, cy;
    w.for_each_contact([&](const ContactView& c) {
        i.push_back(c.i);
        j.push_back(c.j);
        with_wall.push_back(c.with_wall);
        model.push_back(static_cast<std::uint32_t>(c.model));
        nx.push_back(c.nx);
        ny.push_back(c.ny);
        overlap.push_back(c.overlap);
        fn.push_back(c.fn);
        fs.push_back(c.fs);
        cx.push_back(c.cx);
        cy.push_back(c.cy);
    });
    py::array_t<bool> ww(static_cast<py::ssize_t>(with_wall.size()));
    std::copy(with_wall.begin(), with_wall.end(), ww.mutable_data());
    py::dict d;
    d["i"] = array_copy(i);
    d["j"] = array_copy(j);
    d["with_wall"] = ww;
    d["model"] = array_copy(model);
    d["nx"] = array_copy(nx);
    d["ny"] = array_copy(ny);
    d["overlap"] = array_copy(overlap);
    d["fn"] = array_copy(fn);
    d["fs"] = array_copy(fs);
    d["cx"] = array_copy(cx);
    d["cy"] = array_copy(cy);
    return d;
}

// One model's contact table as columns (copies): i, j (a wall index for wall contacts) and the
// model's named state (engine/models/state_fields.hpp).
template <class M>
py::dict table_columns(const ContactTable<M>& t) {
    static_assert(DescribesState<M>, "every model of ModelList lists its state fields (state_fields.hpp)");
    py::dict d;
    std::vector<std::uint32_t> i, j;
    for (const ContactPair& pr : t.pair) {
        i.push_back(pr.i);
        j.push_back(pr.j);
    }
    d["i"] = array_copy(i);
    d["j"] = array_copy(j);
    for (const auto& field : M::state_fields()) {
        std::vector<double> v;
        v.reserve(t.size());
        for (std::size_t k = 0; k < t.size(); ++k) v.push_back(field.read(t.state[k], t.cold[k]));
        d[field.name] = array_copy(v);
    }
    return d;
}

py::dict contact_table(const World& w, const std::string& model, bool walls) {
    std::optional<py::dict> d;
    std::apply([&](auto... m) {
        ((model == decltype(m)::name
              ? (void)(d = walls ? table_columns(w.wall_table<decltype(m)>()) : table_columns(w.ball_table<decltype(m)>()))
              : (void)0),
         ...);
    }, ModelList{});
    if (!d) {
        std::string names;
        for (const auto& n : model_names()) names += (names.empty() ? "" : ", ") + n;
        throw InputError("World.contact_table: no contact model '" + model + "' (expected one of " + names + ")");
    }
    return *d;
}

py::dict crack_columns(const World& w) {
    const auto& cr = w.cracks();
    auto column = [&](auto get) {
        using T = decltype(get(cr.front()));
        std::vector<T> v;
        v.reserve(cr.size());
        for (const Crack& c : cr) v.push_back(get(c));
        return array_copy(v);
    };
    py::dict d;
    d["step"] = column([](const Crack& c) { return c.step; });
    d["time"] = column([](const Crack& c) { return c.time; });
    d["x"] = column([](const Crack& c) { return c.x; });
    d["y"] = column([](const Crack& c) { return c.y; });
    d["angle_deg"] = column([](const Crack& c) { return c.angle_deg; });
    d["shear"] = column([](const Crack& c) { return static_cast<std::uint8_t>(c.type == CrackType::Shear); });
    d["id1"] = column([](const Crack& c) { return c.id1; });
    d["id2"] = column([](const Crack& c) { return c.id2; });
    d["stress"] = column([](const Crack& c) { return c.stress; });
    d["strength"] = column([](const Crack& c) { return c.strength; });
    d["normal_stress"] = column([](const Crack& c) { return c.normal_stress; });
    d["length"] = column([](const Crack& c) { return c.length; });
    return d;
}

// Runs `steps` steps with the GIL released, in chunks of `every` (all at once when 0): after each
// chunk Ctrl-C is looked at (KeyboardInterrupt at a step boundary) and `callback(world)` is called.
void run_steps(py::object self, std::uint64_t steps, std::uint64_t every, const py::object& callback) {
    World& w = self.cast<World&>();
    const std::uint64_t chunk = every ? every : std::min<std::uint64_t>(steps, 1000);
    std::uint64_t done = 0;
    while (done < steps) {
        const std::uint64_t n = std::min(chunk, steps - done);
        {
            py::gil_scoped_release release;
            w.run(n);
        }
        done += n;
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        if (every && !callback.is_none()) callback(self);
    }
}

}  // namespace

void bind_world(py::module_& m) {
    py::class_<Wall>(m, "Wall", "A wall: a segment with a prescribed velocity (a platen, a box side).")
        .def_readonly("name", &Wall::name)
        .def_property_readonly("p0", [](const Wall& w) { return as_tuple(w.p0); }, "end point (x, y) [m]")
        .def_property_readonly("p1", [](const Wall& w) { return as_tuple(w.p1); }, "end point (x, y) [m]")
        .def_property(
            "velocity", [](const Wall& w) { return as_tuple(w.velocity); },
            [](Wall& w, std::pair<double, double> v) { w.velocity = {v.first, v.second}; }, "prescribed velocity (vx, vy) [m/s]")
        .def_property_readonly("force", [](const Wall& w) { return as_tuple(w.force); },
                               "force the grains exert on the wall this step (fx, fy) [N]")
        .def_property_readonly("displacement", [](const Wall& w) { return as_tuple(w.displacement); }, "since creation [m]");

    py::class_<World>(m, "World",
                      "The DEM world: disks (structure of arrays), walls, contacts, the crack log.\n"
                      "Particle arrays are numpy views of the engine's storage, no copy. Read-only where a write would\n"
                      "break an invariant (positions and radii: the contact search; masses; ids); velocities, spins and\n"
                      "groups may be written. Views are valid until particles are added or removed: take them again then.")
        .def(py::init([](const Scenario& sc, bool place_particles) {
                 if (place_particles) return build_world(sc);
                 World w(sc.world);
                 for (const auto& wall : sc.walls) w.add_wall(wall);
                 w.set_default_models(sc.ball_ball, sc.ball_wall);
                 return w;
             }),
             py::arg("scenario"), py::arg("place_particles") = true,
             "The world a scenario describes: its [simulation] settings, [[walls]], contact models and (when\n"
             "place_particles) its [particles].")
        .def("copy", [](const World& w) { return World(w); }, "An independent copy (a saved state to go back to).")
        .def("add_particle", &World::add_particle, py::arg("x"), py::arg("y"), py::arg("radius"), py::arg("density"),
             py::arg("group") = 0, "Adds a disk [m, m, m, kg/m^3]; returns its index.")
        .def(
            "fix", [](World& w, std::uint32_t i) {
                if (i >= w.particles().size()) throw InputError("World.fix: no particle " + std::to_string(i));
                w.particles().inv_mass[i] = 0.0;
                w.particles().inv_inertia[i] = 0.0;
            },
            py::arg("i"), "Fixes particle i (infinite mass: it neither moves nor turns).")
        .def(
            "fix_rotation", [](World& w, std::uint32_t i) {
                if (i >= w.particles().size()) throw InputError("World.fix_rotation: no particle " + std::to_string(i));
                w.particles().inv_inertia[i] = 0.0;
            },
            py::arg("i"), "Particle i translates but does not turn.")
        .def_property_readonly("x", [](py::object s) { return array_view(s.cast<World&>().particles().x, s, false); }, "[m]")
        .def_property_readonly("y", [](py::object s) { return array_view(s.cast<World&>().particles().y, s, false); }, "[m]")
        .def_property_readonly("vx", [](py::object s) { return array_view(s.cast<World&>().particles().vx, s, true); }, "[m/s]")
        .def_property_readonly("vy", [](py::object s) { return array_view(s.cast<World&>().particles().vy, s, true); }, "[m/s]")
        .def_property_readonly("theta", [](py::object s) { return array_view(s.cast<World&>().particles().theta, s, false); }, "[rad]")
        .def_property_readonly("omega", [](py::object s) { return array_view(s.cast<World&>().particles().omega, s, true); }, "[rad/s]")
        .def_property_readonly("radius", [](py::object s) { return array_view(s.cast<World&>().particles().radius, s, false); }, "[m]")
        .def_property_readonly("density", [](py::object s) { return array_view(s.cast<World&>().particles().density, s, false); }, "[kg/m^3]")
        .def_property_readonly("inv_mass", [](py::object s) { return array_view(s.cast<World&>().particles().inv_mass, s, false); },
                               "1/m [1/kg]; 0 = fixed")
        .def_property_readonly("fx", [](py::object s) { return array_view(s.cast<World&>().particles().fx, s, false); },
                               "unbalanced force of the last step, x [N]: contacts + gravity, before local damping (a fixed\n"
                               "particle: its contacts only); 0 before the first step")
        .def_property_readonly("fy", [](py::object s) { return array_view(s.cast<World&>().particles().fy, s, false); },
                               "unbalanced force of the last step, y [N] (as fx)")
        .def_property_readonly("moment", [](py::object s) { return array_view(s.cast<World&>().particles().moment, s, false); },
                               "moment of the last step's contacts [N m], before local damping")
        .def_property_readonly("group", [](py::object s) { return array_view(s.cast<World&>().particles().group, s, true); })
        .def_property_readonly("id", [](py::object s) { return array_view(s.cast<World&>().particles().id, s, false); },
                               "stable user ids (survive re-ordering)")
        .def("__len__", [](const World& w) { return w.particles().size(); })
        .def_property_readonly("walls", [](py::object s) {
            py::list l;
            for (Wall& w : s.cast<World&>().walls()) l.append(py::cast(&w, py::return_value_policy::reference_internal, s));
            return l;
        }, "the walls (live objects: set a velocity to move one)")
        .def_property_readonly("time", &World::time, "simulated time [s]")
        .def_property_readonly("step_count", &World::step_count)
        .def("timestep", &World::timestep, "The timestep of the next step [s] (searches contacts first when needed).")
        .def_property_readonly("critical_timestep", &World::critical_timestep, "[s]")
        .def_property("threads", &World::threads, &World::set_threads, "OpenMP threads of the next step (set N > 0 for exactly N, 0 for auto: chosen by measurement as the run goes); results are identical for any count")
        .def("step", [](World& w) { py::gil_scoped_release release; w.step(); }, "One step.")
        .def("run", &run_steps, py::arg("steps"), py::arg("every") = 0, py::arg("callback") = py::none(),
             "Runs `steps` steps; every `every` steps calls callback(world). Ctrl-C raises KeyboardInterrupt at a\n"
             "step boundary and leaves the world usable.")
        .def("unbalanced_force_ratio", &World::unbalanced_force_ratio, "mean unbalanced force / mean contact force [-]")
        .def("contacts", &contact_columns,
             "Every contact as numpy columns: i, j (a wall index when with_wall), model (index in model_names), normal\n"
             "(nx, ny), overlap [m], fn (compression > 0) and fs [N], contact point (cx, cy) [m].")
        .def("contact_table", &contact_table, py::arg("model"), py::arg("walls") = false,
             "One model's contacts with their named state as numpy columns (copies): i, j (a wall index when walls)\n"
             "and the model's fields, e.g. parallel_bond: bonded, bond_fn, bond_fs [N], bond_moment [N m], tensile_strength\n"
             "[Pa]; burgers: normal_force [N], normal_kelvin, normal_dashpot [m], ... (docs/python.md lists them).")
        .def("cracks", &crack_columns,
             "The crack log as numpy columns (cracks.csv): step, time [s], x, y [m], angle_deg, shear (1) or tension (0),\n"
             "id1, id2, stress, strength, normal_stress (the bond's average normal stress at failure, tension > 0) [Pa],\n"
             "length [m].")
        .def("crack_counts", [](const World& w) {
            const auto c = w.crack_counts();
            return py::dict(py::arg("tension") = c.tension, py::arg("shear") = c.shear, py::arg("total") = c.total(),
                            py::arg("under_tension") = c.under_tension(),
                            py::arg("under_compression") = c.under_compression(),
                            py::arg("shear_under_tension") = c.shear_under_tension);
        })
        .def("energy", [](const World& w) {
            const EnergyBalance e = w.energy();
            return py::dict(py::arg("kinetic") = e.kinetic, py::arg("strain") = e.strain, py::arg("potential") = e.potential,
                            py::arg("friction") = e.friction, py::arg("viscous") = e.viscous,
                            py::arg("local_damping") = e.local_damping, py::arg("fracture") = e.fracture,
                            py::arg("boundary_work") = e.boundary_work, py::arg("total") = e.total());
        }, "The energy balance [J]; total is constant in exact arithmetic.");
    m.def("model_names", &model_names, "The contact models, in the order of the contacts' model index.");
    m.def(
        "write_pictures",
        [](World& w, const std::filesystem::path& dir, const std::string& tag, const std::string& title) {
            return write_world_pictures(w, dir, tag, title);
        },
        py::arg("world"), py::arg("dir"), py::arg("tag"), py::arg("title") = "",
        "The specimen pictures `creepdem run` draws (docs/pictures.md): grains, bonds and cracks, force chains;\n"
        "PNG files <tag>_*.png in dir; returns their names.");
}

}  // namespace creepdem::python
