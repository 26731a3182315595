#pragma once
// The DEM world: disks, walls, contact tables and the PFC-style cycle.
//
// One cycle (World::step), as in PFC 2D:
//   1. if any particle or wall moved more than half the search skin since the last search, rebuild
//      the contact set (broad phase, merge with existing contacts to keep their history, CSR of
//      force slots per particle) and re-estimate the critical timestep;
//   2. force-displacement: every contact computes its force from the current positions and the
//      mid-step velocities (one tight loop per model table) and writes its own ForceSlot; bonds that
//      break in it are then logged as cracks by a serial pass over that table (crack.hpp);
//   3. law of motion: every particle gathers its slots in a fixed order, adds gravity, applies local
//      non-viscous damping and advances velocity and position by central differences (leapfrog);
//   4. walls gather the forces on them (serial, fixed order) and move with their velocity.
// Steps 2 and 3 are OpenMP loops whose iterations write disjoint data, and every sum is taken in an
// order fixed by the data, so results are bit-identical for any thread count.

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "core/vec2.hpp"
#include "engine/broad_phase.hpp"
#include "engine/contact_table.hpp"
#include "engine/crack.hpp"
#include "engine/models/model_list.hpp"
#include "engine/particles.hpp"
#include "engine/simd4.hpp"
#include "engine/thread_governor.hpp"
#include "engine/wall.hpp"

namespace cereal {
class BinaryOutputArchive;
class BinaryInputArchive;
}  // namespace cereal

namespace creepdem {

struct WorldSettings {
    double thickness = 1.0;         ///< out-of-plane disk thickness t [m]
    Vec2 gravity{0.0, 0.0};         ///< [m/s^2]
    double local_damping = 0.7;     ///< PFC local damping coefficient alpha [-], 0 <= alpha < 1
    double timestep = 0.0;          ///< fixed timestep [s]; 0 = automatic (critical estimate x safety)
    double timestep_safety = 0.8;   ///< safety factor on the critical timestep estimate [-]
    double search_skin = 0.0;       ///< contacts are created below this surface gap [m]; 0 = 0.2 R_min
    int threads = 0;                ///< OpenMP threads; 0 = OpenMP default
};

/// Cumulative mechanical energy bookkeeping [J].
struct EnergyBalance {
    double kinetic = 0.0;        ///< translational + rotational
    double strain = 0.0;         ///< stored in contact springs
    double potential = 0.0;      ///< gravity, -sum m g.x (zero level at the origin)
    double friction = 0.0;       ///< dissipated by contact slip
    double viscous = 0.0;        ///< dissipated by contact dashpots
    double local_damping = 0.0;  ///< dissipated by local damping
    double fracture = 0.0;       ///< bond strain energy released when bonds broke
    double boundary_work = 0.0;  ///< work done on the particles by moving walls
    /// kinetic + strain + potential + dissipated - boundary work: constant in exact arithmetic.
    double total() const {
        return kinetic + strain + potential + friction + viscous + local_damping + fracture - boundary_work;
    }
};

/// One contact, as seen by outputs (VTK, pictures) and protocols.
/// The bond of a contact: none (a model without bonds), intact, or broken (the model's contact
/// law goes on without it).
enum class BondStatus : std::uint8_t { None = 0, Intact = 1, Broken = 2 };

struct ContactView {
    std::uint32_t i, j;    ///< balls (j is the wall index when with_wall)
    bool with_wall;
    std::size_t model;     ///< index in the model list
    double nx, ny;         ///< normal, body 1 -> body 2
    double overlap;        ///< [m]
    double fn, fs;         ///< normal (compression > 0) and shear force [N]; force on body 2 = fn n + fs t, t = (-ny, nx)
    double cx, cy;         ///< contact point [m]
    BondStatus bond = BondStatus::None;
    double failure_ratio = 0.0;  ///< an intact bond's stress over its strength (bond_failure.hpp), 1 at failure [-]
    double bond_moment = 0.0;    ///< an intact bond's moment on body 2 [N m] (0 for bonds without one)
};

/// The world over a list of contact models (a std::tuple of ContactModel types). The project's
/// World is BasicWorld<ModelList>, compiled once in world.cpp; another list (a test's toy model)
/// includes engine/world_impl.hpp and instantiates its own.
template <class Models>
class BasicWorld {
public:
    /// A model of the list with its parameters (ModelSpec for the project's list).
    using Spec = typename ModelSpecOf<Models>::type;
    static constexpr std::size_t kModels = std::tuple_size_v<Models>;

    explicit BasicWorld(WorldSettings settings = {});

    // ---- set-up -----------------------------------------------------------------------------
    std::uint32_t add_particle(double x, double y, double radius, double density, std::uint32_t group = 0);
    std::uint32_t add_wall(const Wall& wall);
    /// Model given to new ball-ball and ball-wall contacts unless a rule says otherwise.
    void set_default_models(const Spec& ball_ball, const Spec& ball_wall);
    /// A rule picks the model of each new ball-ball contact: returns an index into `specs`.
    using ContactRule = std::function<std::size_t(const ParticleStore&, std::uint32_t i, std::uint32_t j)>;
    void set_contact_rule(std::vector<Spec> specs, ContactRule rule);
    /// Removes particles (and their contacts); remaining particles keep their order.
    void remove_particles(const std::vector<bool>& remove);
    /// Reorders particles along the cells of the search grid (row-major), for cache locality.
    /// Only allowed before contacts exist; particle ids are kept in ParticleStore::id.
    void sort_particles_spatially();
    /// Changes the radius (and mass) of particle i; contacts are re-searched at the next step.
    void set_radius(std::uint32_t i, double radius);
    /// Bonds the grains now (specimen genesis; PFC "contact method bond gap"): every ball-ball pair
    /// whose surface gap is <= gap_tolerance [m] gets a bonded contact of the model of `bond`, made
    /// by M::create_bonded(params, geometry, id1, id2) (the model must have it, else InputError).
    /// The pair's existing contact, of any model, is replaced; the shear force it carried is kept in
    /// the new contact's linear part when both states expose one. Contacts already bonded are left as
    /// they are. Ball-wall contacts are never bonded. Returns the number of bonds installed.
    /// Contacts that the search finds later get the models of the default/rule, unbonded.
    /// `accept`, when given, restricts the bonding to the pairs it accepts (the Burger's Bonded Model
    /// bonds only the pairs that do not get the creep model).
    using PairFilter = std::function<bool(const ParticleStore&, std::uint32_t i, std::uint32_t j)>;
    std::size_t install_bonds(const Spec& bond, double gap_tolerance, const PairFilter& accept = {});

    // ---- running ----------------------------------------------------------------------------
    void step();
    void run(std::uint64_t steps) {
        for (std::uint64_t s = 0; s < steps; ++s) step();
    }
    /// Changes the gravity (a uniform body force per unit mass) from the next step on [m/s^2].
    void set_gravity(Vec2 g) { settings_.gravity = g; }
    /// Changes the local damping coefficient from the next step on (FIRE solves run undamped) [-].
    void set_local_damping(double alpha) { settings_.local_damping = alpha; }
    /// Sets the clock [s] (the implicit creep mode keeps it on physical time; its solves use pseudo-time).
    void set_time(double t) { time_ = t; }
    /// Fixes the timestep from the next step on [s]; 0 = back to the automatic estimate.
    void set_fixed_timestep(double dt) {
        settings_.timestep = dt;
        dt_ = dt > 0.0 ? dt : settings_.timestep_safety * critical_dt_;
    }
    /// Forces a contact search before the next step (after moving particles by hand).
    void invalidate_contacts() { needs_search_ = true; }
    /// Suspends (false) or restores (true) the failure check of parallel bonds: the physical-time creep
    /// solver evaluates bonds elastically in a trial step and locates their failures in time itself.
    void set_bond_failure(bool on) { bond_failure_ = on; }
    bool bond_failure() const { return bond_failure_; }
    /// Opens (ReturnMapping, Cascade) or closes (None) a trial step of the physical-time creep solver
    /// (ContactKinematics::trial): while open, the laws are evaluated from the state committed when it
    /// opened, and a contact made by a search joins the step at its birth. The models commit and book
    /// their dissipation in their end_creep_step (contact_model.hpp).
    void set_trial_step(TrialStep mode) { trial_step_ = mode; }
    TrialStep trial_step() const { return trial_step_; }
    /// Whether the force loops update four contacts at a time where a model has a batched kernel
    /// (engine/ball_force_loop.hpp; docs/dev/batched-kernels.md): on by default where the processor has
    /// AVX2. The results are the same bits either way; off is for tests and benchmarks of the scalar
    /// kernels. Turning it on without AVX2 leaves it off.
    void set_batched_kernels(bool on) { batched_kernels_ = on && cpu_has_avx2(); }
    bool batched_kernels() const { return batched_kernels_; }

    // ---- state ------------------------------------------------------------------------------
    ParticleStore& particles() { return p_; }
    const ParticleStore& particles() const { return p_; }
    std::span<Wall> walls() { return walls_; }
    std::span<const Wall> walls() const { return walls_; }
    const WorldSettings& settings() const { return settings_; }
    double time() const { return time_; }
    std::uint64_t step_count() const { return steps_; }
    /// Timestep of the next step [s] (searches contacts first if needed).
    double timestep();
    /// Timestep in use now, without searching [s].
    double current_timestep() const { return dt_; }
    double critical_timestep() const { return critical_dt_; }
    /// Per grain, the sums over its contacts of the translational stiffness kn + ks [N/m] and of the
    /// rotational one ks R^2 + k_rot [N m/rad] that the timestep estimate uses (PFC "Timestep Determination").
    void grain_stiffness(std::vector<double>& k_tran, std::vector<double>& k_rot) const;
    /// Which contacts of a wall a stiffness sum counts: all of them, or those carrying force (fn != 0).
    enum class WallContacts { all, loaded };
    /// Summed translational stiffness of a wall's contacts [N/m] (the servo gain k_c, engine/servo.hpp).
    double wall_stiffness(std::uint32_t wall, WallContacts which) const;
    /// The assembly's P-wave modulus along y by the affine (Voigt) estimate [Pa]: every grain moves
    /// with a uniform strain, so C_yyyy = (1/V) sum over the grain contacts carrying force or bonded of
    /// l^2 (kn ny^4 + ks nx^2 ny^2), l the centre distance, n its direction (Cundall & Strack 1979;
    /// docs/theory/physical-time-creep.md §6). An upper bound of the modulus: the wave speed from it is
    /// an upper bound. `volume`: the specimen's (width x height x thickness) [m^3].
    double affine_p_wave_modulus(double volume) const;
    /// OpenMP threads of the next step.
    int threads() const { return threads_; }
    /// Changes the number of OpenMP threads; results do not depend on it. N > 0: exactly N. 0 = auto:
    /// up to all cores, the count chosen by measurement as the run goes (engine/thread_governor.hpp).
    void set_threads(int threads);
    /// Whether the thread count is chosen by measurement (threads = 0), and how.
    bool threads_auto() const { return settings_.threads <= 0; }
    const ThreadGovernor& thread_governor() const { return governor_.governor; }
    std::size_t contact_count() const;        ///< all contacts in the tables (touching or within skin)
    std::size_t active_contact_count() const; ///< contacts carrying force (overlap > 0 or bonded)
    std::uint64_t search_count() const { return searches_; }
    EnergyBalance energy() const;
    /// Mean unbalanced force / mean contact force (PFC "average ratio"); +inf if particles are
    /// pushed (gravity) but no contact carries force, 0 if nothing is loaded at all.
    double unbalanced_force_ratio() const;
    /// Mean of sqrt(fn^2 + fs^2) over the contacts carrying force (those for_each_contact shows, in
    /// its order, so the same bits), 0 when none does [N]: the denominator of FIRE's convergence ratio.
    /// Without for_each_contact's geometry, which cost 6 % of a physical-time creep run.
    double mean_contact_force() const;
    /// Which contacts for_each_contact shows: those carrying force, or also the bonds that carry none
    /// (yet: the initial network before the first step).
    enum class ContactsShown { loaded, loaded_and_bonds };
    /// Calls f(ContactView) for every contact carrying force (and every bond, with loaded_and_bonds), in a fixed order.
    void for_each_contact(const std::function<void(const ContactView&)>& f,
                          ContactsShown shown = ContactsShown::loaded) const;
    double kinetic_energy() const;
    /// Every crack (broken bond) so far, in order of occurrence (step, then the model list's table order,
    /// then contact order): the same list for any thread count.
    const std::vector<Crack>& cracks() const { return cracks_; }
    /// Logs the breaks that models have pending now (a bond broken outside the force loop, e.g. by
    /// ParallelBondModel::force_break), at the current positions.
    void log_pending_cracks();
    CrackCounts crack_counts() const { return crack_counts_; }

    // ---- checkpoints (engine/world_state.inl, docs/checkpoints.md) ----------------------------
    /// Writes everything the world needs to continue bit for bit: settings, particles, walls, every
    /// contact's state, the search and force-slot bookkeeping, clock, energies and the crack log. Not
    /// the contact rule (a std::function: the set-up code that made this world makes it again) nor
    /// the thread count (results do not depend on it).
    void save_state(cereal::BinaryOutputArchive& archive) const;
    /// Reads what save_state wrote over this world, which keeps its contact rule and thread count.
    void load_state(cereal::BinaryInputArchive& archive);
    /// A new test begins on this world as it is (a branch from a finished test's state): the clock and
    /// the step count start again at 0 and the crack log empties; grains, contacts (broken bonds
    /// included), walls and energies stay.
    void begin_new_test();

    template <class M>
    ContactTable<M>& ball_table() { return std::get<ContactTable<M>>(ball_tables_); }
    template <class M>
    ContactTable<M>& wall_table() { return std::get<ContactTable<M>>(wall_tables_); }
    template <class M>
    const ContactTable<M>& ball_table() const { return std::get<ContactTable<M>>(ball_tables_); }
    template <class M>
    const ContactTable<M>& wall_table() const { return std::get<ContactTable<M>>(wall_tables_); }

private:
    template <class... M> using TablesOf = std::tuple<ContactTable<M>...>;
    template <class Tuple> struct TablesFor;
    template <class... M> struct TablesFor<std::tuple<M...>> { using type = TablesOf<M...>; };
    using Tables = typename TablesFor<Models>::type;

    template <class Archive>
    void state_fields(Archive& archive);
    void search_contacts();
    void build_slots();  // force slots and per-particle gather lists for the current tables
    template <class M>
    void log_cracks(ContactTable<M>& table);
    void compute_forces();
    void integrate();
    void update_walls();
    void estimate_timestep();
    ContactGeometry geometry(std::uint32_t i, std::uint32_t j, bool with_wall) const;

    WorldSettings settings_;
    int threads_ = 1;
    ThreadGovernorSlot governor_;  // chooses threads_ when settings_.threads = 0; kept by assignment
    ParticleStore p_;
    std::vector<Wall> walls_;
    Tables ball_tables_, wall_tables_;
    std::vector<Spec> specs_;
    ContactRule rule_;
    std::size_t ball_wall_spec_ = 0;

    // Contact search bookkeeping.
    CellGrid grid_;
    std::vector<ContactPair> candidates_, wall_candidates_;
    std::vector<double> x_ref_, y_ref_;      // positions at the last search
    std::vector<Vec2> wall_ref_;             // wall displacement at the last search
    double skin_ = 0.0;
    double max_disp_ = 0.0;                  // max particle displacement since the last search
    double wall_move_ = 0.0;                 // max wall displacement since the last search
    bool needs_search_ = true;
    bool bond_failure_ = true;  // parallel bonds may break (set_bond_failure)
    TrialStep trial_step_ = TrialStep::None;  // the physical-time solver's solve in progress (set_trial_step)
    bool batched_kernels_ = cpu_has_avx2();   // set_batched_kernels
    std::uint64_t searches_ = 0;

    // Force slots and their per-particle gather lists (CSR). Entry = slot << 1 | (1 if body 2).
    std::vector<ForceSlot> slots_;
    std::vector<std::size_t> table_offset_;  // first slot of each table: ball tables, then wall tables
    std::vector<std::uint32_t> gather_start_, gather_entry_;
    std::size_t wall_slot_begin_ = 0;

    double dt_ = 0.0, critical_dt_ = 0.0, time_ = 0.0;
    std::uint64_t steps_ = 0;
    std::vector<double> damping_work_;       // per particle, cumulative [J]
    double retired_dissipation_ = 0.0;       // dissipation of contacts that were deleted
    double retired_fracture_ = 0.0;          // of which fracture energy (broken bonds)
    std::vector<Crack> cracks_;
    CrackCounts crack_counts_;
};

using World = BasicWorld<ModelList>;
extern template class BasicWorld<ModelList>;

}  // namespace creepdem
