#pragma once
// What the two bonded models (parallel bond, smooth joint) share: the strength test of a bond, the
// failure ratio and the forced break of the physical-time creep solver, and the failure record behind
// the crack hook (engine/crack.hpp). Potyondy & Cundall 2004, Sect. 2.2; Itasca PFC manual,
// "Linear Parallel Bond Model" and "Smooth-Joint Model"; docs/theory/contact-models.md §3-4.
//
// Stresses are those at the bond periphery, tension > 0: sigma against the tensile strength sigma_c,
// tau against the shear strength tau_c of the chosen law (ShearStrengthLaw; PFC's: tau_c = c + sigma_n
// tan(phi), sigma_n the average normal stress, compression > 0).

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string_view>

#include "engine/crack.hpp"

namespace creepdem {

/// The readings of the bonded shear-strength law "tau = c + sigma tan(phi)" (docs/models/parallel-bond.md,
/// "Shear-strength law"). sigma_n is the bond's average normal stress F_n/A, compression > 0.
enum class ShearStrengthLaw : std::uint8_t {
    Pfc = 0,            ///< tau_c = c + sigma_n tan(phi): tension lowers it, to 0 at -sigma_n = c/tan(phi) (PFC manual)
    TensionCutoff = 1,  ///< tau_c = c + max(sigma_n, 0) tan(phi): compression raises it, tension leaves c
    AsPrinted = 2,      ///< tau_c = c - sigma_n tan(phi): the paper's sigma read tension-positive, as printed
};

/// The scenario names of the laws: "pfc", "tension_cutoff", "as_printed".
std::string_view to_string(ShearStrengthLaw law);
/// The law named `name`; false when no law has that name.
bool parse_shear_strength_law(std::string_view name, ShearStrengthLaw& law);

class TableReader;
/// Reads the optional key `shear_strength_law` (default "pfc") of a bonded model's table.
ShearStrengthLaw read_shear_strength_law(TableReader& table);

/// The shear strength tau_c [Pa] of a bond with cohesion c [Pa], average normal stress sigma_n [Pa]
/// (compression > 0) and friction tan(phi) [-], under `law`.
inline double bond_shear_strength(double cohesion, double sigma_n, double tan_phi, ShearStrengthLaw law) {
    switch (law) {
        case ShearStrengthLaw::TensionCutoff: return cohesion + std::max(sigma_n, 0.0) * tan_phi;
        case ShearStrengthLaw::AsPrinted: return cohesion - sigma_n * tan_phi;
        case ShearStrengthLaw::Pfc: break;
    }
    return cohesion + sigma_n * tan_phi;
}

/// The outcome of a strength test: which mode broke the bond (none: CrackType{}), with the stress it
/// reached and the strength it met.
struct BondCheck {
    CrackType type{};
    double stress = 0.0;    ///< [Pa]
    double strength = 0.0;  ///< [Pa]
    bool broke() const { return type != CrackType{}; }
};

/// The strength test, tension first, then shear (PFC's order). `shear()` returns {tau, tau_c}; it is
/// called only when the bond holds in tension, so the force loop pays for it only then.
template <class Shear>
BondCheck check_bond_strength(double sigma, double sigma_c, Shear&& shear) {
    if (sigma >= sigma_c) return {CrackType::Tension, sigma, sigma_c};
    const auto [tau, tau_c] = shear();
    if (tau >= tau_c) return {CrackType::Shear, tau, tau_c};
    return {};
}

/// How close a bond is to breaking: max(sigma/sigma_c, tau/tau_c), >= 1 exactly when the strength test
/// breaks it (tau_c <= 0 counts as broken in shear). The physical-time creep solver locates failures in
/// time on it (as PFC's stress-corrosion model does, Potyondy 2007).
inline double bond_failure_ratio(double sigma, double sigma_c, double tau, double tau_c) {
    const double shear = tau_c > 0.0 ? tau / tau_c : std::numeric_limits<double>::infinity();
    return std::max(sigma / sigma_c, shear);
}

/// The mode nearer its strength, for a break made now (an event the creep solver located in time,
/// whose stress is within its tolerance of the strength).
inline BondCheck nearer_failure_mode(double sigma, double sigma_c, double tau, double tau_c) {
    const bool shear = !(tau_c > 0.0) || tau / tau_c > sigma / sigma_c;
    return shear ? BondCheck{CrackType::Shear, tau, tau_c} : BondCheck{CrackType::Tension, sigma, sigma_c};
}

/// The failure record of one bonded contact, and its side of the crack hook. The strength a crack met
/// is not stored: it is sigma_c, or tau_c of the normal stress kept here, and the model puts it back
/// in take_crack() from its own constants (the same operations, so the same bits), which keeps the
/// contact state of the force loop at its size. The flag of a break not yet logged is a byte the model
/// keeps apart (`pending`, CrackType or 0): the force loop tests it on every contact, so a model with a
/// cold part (cold_state.hpp) keeps it hot and this record cold.
struct BondFailure {
    double fracture_energy = 0.0;    ///< bond strain energy released when it broke [J]
    double stress = 0.0;             ///< sigma or tau at failure [Pa]
    double normal_stress = 0.0;      ///< the bond's average normal stress -F_n/A at failure, tension > 0 [Pa]

    /// Records a break for the crack log (the caller books the fracture energy). `normal_stress_at_failure`:
    /// -F_n/A before the bond lets go, tension > 0 [Pa].
    void record(const BondCheck& c, double normal_stress_at_failure, std::uint8_t& pending) {
        pending = static_cast<std::uint8_t>(c.type);
        stress = c.stress;
        normal_stress = normal_stress_at_failure;
    }
    /// The report of the pending break, and the flag cleared. `bond_radius` R_bar [m]: the crack length
    /// is the bond diameter 2 R_bar (2D, per unit thickness). The strength met: `tensile_strength` for
    /// a tension crack, else tau_c(cohesion, -normal_stress, tan_phi, law) (bond_shear_strength).
    CrackReport take_crack(std::uint8_t& pending, double bond_radius, double tensile_strength, double cohesion,
                           double tan_phi, ShearStrengthLaw law) const {
        const auto type = static_cast<CrackType>(pending);
        pending = 0;
        const double strength = type == CrackType::Tension
                                    ? tensile_strength
                                    : bond_shear_strength(cohesion, -normal_stress, tan_phi, law);
        return {type, stress, strength, normal_stress, 2.0 * bond_radius};
    }
};

}  // namespace creepdem
