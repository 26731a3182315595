// A model that lacks a required function (persists) cannot enter a model list: the World over it
// must not compile, with the ContactModel message of engine/models/contact_model.hpp.
#include <string_view>
#include <tuple>

#include "engine/world.hpp"

namespace {
struct IncompleteModel {
    static constexpr std::string_view name = "incomplete";
    struct Params {};
    struct State {
        double fn = 0.0, fs = 0.0;
    };
    static Params read(creepdem::TableReader&) { return {}; }
    static State create(const Params&, const creepdem::ContactGeometry&) { return {}; }
    static creepdem::ContactForce update(State&, const creepdem::ContactKinematics&, double) { return {}; }
    static double translational_stiffness(const State&) { return 0.0; }
    static double normal_stiffness(const State&) { return 0.0; }
    static double rotational_stiffness(const State&) { return 0.0; }
    static double strain_energy(const State&, double) { return 0.0; }
    static double dissipated_energy(const State&) { return 0.0; }
    static double friction_energy(const State&) { return 0.0; }
};
}  // namespace

int creepdem_probe_incomplete_model() { return static_cast<int>(creepdem::BasicWorld<std::tuple<IncompleteModel>>::kModels); }
