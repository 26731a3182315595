#pragma once
// The scenario text shared by the protocol tests on a bonded specimen: single-threaded, a specimen file
// that the tests replace by a Specimen object, and the contact models of the paper's Table 7 (linear part
// and bond both at E = 1.45 GPa, kn/ks = 1.5, grain friction 0.5, frictionless platens).

#include <string>

#include "specimen/genesis.hpp"

namespace creepdem::test {

/// The [contacts.ball_ball], [contacts.ball_wall] and [contacts.bond] tables of Table 7, with the bonds'
/// `cohesion` [Pa] (Table 7: 11e6; Potyondy & Cundall's choice c = sigma_c: 30e6).
inline std::string table7_contact_tables(double cohesion) {
    return R"([contacts.ball_ball]
model = "linear"
effective_modulus = 1.45e9
stiffness_ratio = 1.5
friction = 0.5
[contacts.ball_wall]
model = "linear"
effective_modulus = 1.45e9
stiffness_ratio = 1.5
friction = 0.0
[contacts.bond]
model = "parallel_bond"
effective_modulus = 1.45e9
stiffness_ratio = 1.5
friction = 0.5
bond_effective_modulus = 1.45e9
bond_stiffness_ratio = 1.5
tensile_strength = 30e6
cohesion = )" + std::to_string(cohesion) + R"(
friction_angle_deg = 30.0
)";
}

/// Everything up to the [protocol] table. `cohesion` [Pa] of the bonds (see table7_contact_tables);
/// `contacts_extra` lines go into [contacts] (e.g. the creep group).
inline std::string rock_scenario_head(const std::string& name, double cohesion, const std::string& contacts_extra = "") {
    return "name = \"" + name + R"("
[simulation]
timestep = "auto"
threads = 1
[specimen]
file = "unused.csv"
[contacts]
bond_gap_tolerance = 1e-6
)" + contacts_extra + table7_contact_tables(cohesion);
}

/// The [contacts.creep] table of Table 7 (Burgers, E1 = E2 = 0.1 GPa) with the physical viscosities
/// (eta1 = 2.16e11, eta2 = 2.16e12 Pa s, the paper's values x its time scale) divided by `divisor`.
inline std::string table7_creep_table(double divisor = 1.0) {
    return "[contacts.creep]\nmodel = \"burgers\"\nkelvin_modulus = 0.1e9\nkelvin_viscosity = " + std::to_string(2.16e11 / divisor) +
           "\nmaxwell_modulus = 0.1e9\nmaxwell_viscosity = " + std::to_string(2.16e12 / divisor) + "\nfriction = 0.5\n";
}

/// The tiny bonded specimen of the creep tests: 10 mm x 20 mm, ~400 grains (genesis seed 5).
inline Specimen tiny_rock_specimen() {
    GenesisDef g;
    g.width = 0.01;
    g.height = 0.02;
    g.effective_modulus = 1.45e9;
    g.stiffness_ratio = 1.5;
    g.seed = 5;
    return make_specimen(g, 1);
}

}  // namespace creepdem::test
