#pragma once
// Crack log: one record per broken bond (Potyondy & Cundall 2004: every parallel-bond failure is a
// micro-crack, typed tension or shear). docs/models/parallel-bond.md, "Crack log".
//
// The engine hook (world_step.inl, compute_forces): a model whose update() can break a bond provides
//     static bool crack_pending(const State&);   // cheap test, called inside the parallel force loop
//     static CrackReport take_crack(State&);     // returns the report and clears the flag
// (take_crack(State&, Cold&) for a model with a cold part, engine/models/cold_state.hpp).
// The kernel only sets a flag in its own State (no shared writes). The loop ORs the flags into an
// OpenMP reduction; only when it is set does a serial pass walk that table in row order and call
// take_crack, so the log has the same order for any thread count. The World adds what the kernel
// does not know (step, time, contact point, orientation, grain ids).

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "engine/models/cold_state.hpp"

namespace creepdem {

enum class CrackType : std::uint8_t { Tension = 1, Shear = 2 };

std::string_view to_string(CrackType type);

/// What a model knows about a bond failure (returned by M::take_crack).
struct CrackReport {
    CrackType type = CrackType::Tension;
    double stress = 0.0;    ///< sigma (tension, tension > 0) or tau (shear) at the bond periphery at failure [Pa]
    double strength = 0.0;  ///< the strength it reached: sigma_c, or the shear strength tau_c [Pa]
    /// The bond's average normal stress -F_n/A at failure, tension > 0 [Pa]: its sign is the second
    /// classification of a crack (a shear crack under tension sits beyond the Mohr-Coulomb apex).
    double normal_stress = 0.0;
    double length = 0.0;    ///< crack length = bond diameter 2 R_bar (2D, per unit thickness) [m]
};

/// One crack (broken bond), as logged by World::cracks() and written to cracks.csv.
struct Crack {
    std::uint64_t step = 0;   ///< World::step_count() during the step in which the bond broke
    double time = 0.0;        ///< World::time() at the start of that step (the forces are computed there) [s]
    double x = 0.0, y = 0.0;  ///< contact point at failure [m]
    /// Angle of the crack line from the +x axis, counter-clockwise, in [0, 180) [deg]. The crack lies
    /// in the contact plane, i.e. perpendicular to the contact normal: angle = atan2(ny, nx) + 90 deg
    /// (mod 180). Two grains side by side (horizontal normal) give a vertical crack, 90 deg.
    double angle_deg = 0.0;
    CrackType type = CrackType::Tension;
    std::uint32_t id1 = 0, id2 = 0;  ///< user ids (ParticleStore::id) of the two grains, body 1 and body 2
    double stress = 0.0;             ///< see CrackReport [Pa]
    double strength = 0.0;           ///< see CrackReport [Pa]
    double normal_stress = 0.0;      ///< see CrackReport [Pa], tension > 0
    double length = 0.0;             ///< see CrackReport [m]
    std::string_view model;          ///< name of the contact model (static storage)

    friend bool operator==(const Crack&, const Crack&) = default;
};

/// Cracks counted by the criterion that broke them (tension, shear) and, within each, by the sign of the
/// bond's average normal stress at failure ("under tension": > 0; zero and compression count as
/// "under compression").
struct CrackCounts {
    std::size_t tension = 0;
    std::size_t shear = 0;
    std::size_t tension_under_tension = 0;  ///< tension cracks whose bond was in average tension
    std::size_t shear_under_tension = 0;    ///< shear cracks whose bond was in average tension
    std::size_t total() const { return tension + shear; }
    std::size_t under_tension() const { return tension_under_tension + shear_under_tension; }
    std::size_t under_compression() const { return total() - under_tension(); }
    /// Books one crack.
    void add(CrackType type, double normal_stress) {
        const bool pulled = normal_stress > 0.0;
        if (type == CrackType::Tension) {
            ++tension;
            tension_under_tension += pulled;
        } else {
            ++shear;
            shear_under_tension += pulled;
        }
    }
};

/// Crack line angle [deg, 0 <= a < 180] for a contact normal (nx, ny) (see Crack::angle_deg).
double crack_angle_deg(double nx, double ny);

/// cracks.csv: a header line and one row per crack, in log order. Columns:
/// step,time,x,y,angle_deg,type,id1,id2,stress,strength,normal_stress,length,model (SI units; numbers in the
/// shortest form that reads back to the same double).
std::string cracks_csv(std::span<const Crack> cracks);

/// A contact model that reports bond failures to the crack log (see the top of this file).
template <class M>
concept ReportsCracks = requires(typename M::State& s, const typename M::State& cs, ColdStateOf<M>& c) {
    { M::crack_pending(cs) } -> std::same_as<bool>;  // from the hot state: read in the force loop
    requires requires { { M::take_crack(s) } -> std::same_as<CrackReport>; }
        || requires { { M::take_crack(s, c) } -> std::same_as<CrackReport>; };
};

/// The pending crack's report of one contact, its cold part passed where the model has one.
template <ReportsCracks M>
CrackReport take_crack_of(typename M::State& s, ColdStateOf<M>& c) {
    if constexpr (HasColdState<M>) return M::take_crack(s, c);
    else return M::take_crack(s);
}

}  // namespace creepdem
