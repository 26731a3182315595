#pragma once
// A run as described by a scenario file (docs/scenario.md): plain definition structs, filled and
// validated by read_scenario() before anything runs. The engine never sees TOML.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/models/model_list.hpp"
#include "engine/wall.hpp"
#include "engine/world.hpp"
#include "specimen/genesis.hpp"
#include "specimen/random_placement.hpp"
#include "specimen/specimen_cache.hpp"

namespace creepdem {

/// "settle": run under the given loads (gravity, moving walls) until a duration, a step count or
/// quasi-static equilibrium (unbalanced-force ratio below a limit), whichever comes first.
struct SettleProtocolDef {
    double duration = 0.0;               ///< simulated time [s]; 0 = no limit
    std::uint64_t max_steps = 0;         ///< 0 = no limit
    double stop_unbalanced_ratio = 0.0;  ///< stop when the ratio falls below this; 0 = never
    double min_duration = 0.0;           ///< the ratio test starts after this time [s]
};

/// "uniaxial": unconfined compression between two platens at a constant axial strain rate, until the
/// stress has fallen below a fraction of its peak (Potyondy & Cundall 2004, the UCS test).
struct UniaxialProtocolDef {
    double strain_rate = 0.2;            ///< axial strain rate [1/s]; each platen moves at rate * H0 / 2
    double stop_fraction = 0.7;          ///< stop once post-peak stress < stop_fraction * peak [-]
    double max_strain = 0.05;            ///< stop at this axial strain in any case [-]
    std::uint64_t max_steps = 0;         ///< 0 = no limit
    std::uint64_t ramp_steps = 2000;     ///< platen speed ramps up linearly over these steps
    double relax_ratio = 1e-3;           ///< before loading: cycle until the unbalanced ratio is below this
    std::uint64_t relax_max_steps = 20000;
    double imbalance_warning = 0.1;      ///< warn when |F_top - F_bottom| / mean exceeds this pre-peak [-]
    /// Lateral stress held by servo-controlled side walls [Pa]; 0 = unconfined (no side walls). When
    /// > 0 the specimen is consolidated to it isotropically before the loading (a triaxial test).
    double confining_stress = 0.0;
    /// "explicit" (time steps of the real masses) or "implicit": the loading in physical time, as
    /// displacement increments with creep steps between equilibrium solves (docs/uniaxial-physical-time.md).
    std::string solver = "explicit";
    double strain_increment = 2e-5;         ///< implicit: axial strain per loading step, at most [-]
    double event_strain_tolerance = 1e-6;   ///< implicit: bond failures located to this axial strain [-]
    double equilibrium_tolerance = 1e-6;    ///< implicit: FIRE unbalanced ratio [-]
    std::uint64_t max_relaxation_cycles = 200000;  ///< implicit: FIRE cycles per solve before giving up
    std::uint64_t max_cascade_cycles = 2000000;    ///< implicit: cycles of one cascade before it stops the test
};

/// "brazilian": the specimen trimmed to the largest centred disc and compressed along a diameter
/// between the two platens (the Brazilian test, ISRM 1978): sigma_t = 2 F / (pi D t).
struct BrazilianProtocolDef {
    double strain_rate = 0.2;            ///< platen approach rate over the diameter [1/s]
    double stop_fraction = 0.7;          ///< stop once post-peak force < stop_fraction * peak [-]
    double max_strain = 0.05;            ///< stop at this platen displacement / D in any case [-]
    std::uint64_t max_steps = 0;
    std::uint64_t ramp_steps = 2000;
    double relax_ratio = 1e-3;
    std::uint64_t relax_max_steps = 20000;
};

/// One stage of a creep test: hold `stress` for `duration` of physical time.
struct CreepStageDef {
    double stress = 0.0;     ///< axial stress held by the servo platen [Pa]
    double duration = 0.0;   ///< physical duration [s] (86400 s = 24 h)
};

/// "creep": multi-stage creep under a servo-controlled platen (Xia et al. 2021, Sect. 3, Fig. 7).
struct CreepProtocolDef {
    std::vector<CreepStageDef> stages;
    /// When not empty, the stages' stresses are these fractions of the specimen's strength, measured
    /// first by a uniaxial (or, when confined, triaxial) test of the same specimen at
    /// strength_strain_rate (run/strength_first.hpp); the stages' `stress` is set from them then.
    std::vector<double> stress_ratios;
    double strength_strain_rate = 0.5;   ///< [1/s] the strength test's axial strain rate
    /// [Pa] the strength the ratios are of, when known (a strength test of the same specimen run
    /// before: its ucs_Pa); 0 = measure it first. A study of many ratios measures it once.
    double given_strength = 0.0;
    double measured_strength = 0.0;      ///< [Pa] the strength the stages were set from, measured or given (0: stresses were given)
    /// Time scale k: physical seconds per simulated second. Every viscosity is divided by k, so a stage
    /// of physical duration T runs T/k of simulated time (docs/theory/time-scale.md; docs/creep.md).
    double time_scale = 1.0;
    double servo_relaxation = 0.5;       ///< PFC servo alpha [-]
    double servo_max_velocity = 0.5;     ///< [m/s] simulated; fast, so that a load step costs little scaled time
    double hold_tolerance = 0.02;        ///< the stage's target counts as held within this relative error [-]
    double failure_strain = 0.05;        ///< creep failure at this axial strain [-]
    double failure_rate_factor = 10.0;   ///< creep failure when the strain rate exceeds this x the stage minimum [-]
    std::uint64_t rate_window = 10;      ///< history samples each side for the strain rate
    std::uint64_t max_steps = 0;
    double relax_ratio = 1e-3;
    std::uint64_t relax_max_steps = 20000;
    /// "explicit" (time-scaled PFC cycling, the default) or "implicit": creep in physical time, exact
    /// exponential creep steps between FIRE equilibrium solves (docs/creep-physical-time.md).
    std::string solver = "explicit";
    double rate_tolerance = 0.025;          ///< implicit: target of the viscous-rate indicator rho [-] (0.2 moved failure times by 8 %: T6)
    double equilibrium_tolerance = 1e-6;    ///< implicit: FIRE unbalanced ratio [-]
    double event_time_tolerance = 1e-6;     ///< implicit: bond failures located to this x the stage duration [-]
    double max_step_fraction = 0.2;         ///< implicit: h <= this x the stage duration [-]
    double min_step_factor = 1e-4;          ///< implicit: h >= this x the shortest viscous time [-]
    std::uint64_t max_relaxation_cycles = 200000;  ///< implicit: FIRE cycles per solve before giving up
    std::uint64_t max_cascade_cycles = 2000000;    ///< implicit: cycles of one cascade before "runaway"
    std::uint64_t max_load_solves = 5000;          ///< implicit: trial solves of one load ramp before "failure"
    /// Lateral stress held by servo-controlled side walls [Pa]; 0 = unconfined. When > 0 the specimen
    /// is consolidated to it isotropically before the first stage; stage stresses are the axial stress.
    double confining_stress = 0.0;
};

using ProtocolDef = std::variant<SettleProtocolDef, UniaxialProtocolDef, CreepProtocolDef, BrazilianProtocolDef>;

/// Bonds installed before the protocol runs (PFC "contact method bond gap").
struct BondingDef {
    ModelSpec bond;                      ///< the bonded model and its parameters
    double gap_tolerance = 0.0;          ///< pairs with surface gap <= this get a bond [m]
    /// Burger's Bonded Model: contacts touching the creep group get this model instead of a bond.
    std::optional<ModelSpec> creep;
    double creep_group_radius = 0.45e-3; ///< grains with R >= this form the creep group (paper: group 2) [m]
    std::string creep_rule = "either";   ///< "either": a contact with a group-2 grain creeps; "both": both grains
};

/// A pre-existing flaw of the specimen (Xia et al. 2021 Sect. 2.5): a straight segment.
/// width > 0: an open slot, the grains inside it are removed; width == 0: a closed flaw, the contacts
/// whose centre line crosses the segment get the smooth-joint model with the flaw's orientation.
struct FlawSpec {
    double centre_x = 0.0, centre_y = 0.0;  ///< centre of the segment [m]
    double length = 0.0;                    ///< [m]
    double angle_deg = 0.0;                 ///< from +x (horizontal), counter-clockwise [deg]
    double width = 0.0;                     ///< open slot width [m]; 0 = closed (smooth-jointed) flaw
};

struct OutputDef {
    std::filesystem::path dir;           ///< output directory (relative paths: to the working directory)
    std::uint64_t history_every = 1000;  ///< steps between history rows
    std::uint64_t snapshot_every = 0;    ///< steps between VTK snapshots; 0 = none besides vtk_frames
    /// VTK frames of a test at even fractions of its progress, the first and last state included
    /// (LabTest::progress); 2 = the first and last only.
    std::uint32_t vtk_frames = 20;
    bool vtk = true;
    double flush_seconds = 10.0;         ///< wall-clock interval for rewriting history.csv [s]
    /// Wall-clock seconds between checkpoints of a test on a specimen (docs/checkpoints.md); 0 = only
    /// when interrupted.
    double checkpoint_every = 600.0;
    /// A completed test on a specimen writes DIR/final_state.bin, which other tests can start from
    /// ([specimen] state, docs/checkpoints.md "Branching").
    bool final_state = false;
};

struct Scenario {
    std::string file;                    ///< path as given
    std::string text;                    ///< the file's own text (copied into summary.json)
    std::vector<std::string> overrides;  ///< command-line "key=value" overrides applied to it, in order
    std::string name;
    std::uint64_t seed = 1;
    WorldSettings world;
    std::vector<Wall> walls;
    ModelSpec ball_ball;
    ModelSpec ball_wall;
    std::optional<RandomParticlesDef> random_particles;
    std::optional<SpecimenDef> specimen;
    std::optional<BondingDef> bonding;
    std::vector<FlawSpec> flaws;         ///< [[flaws]] tables, applied after bonding
    /// [contacts.joint]: the smooth-joint model of the closed flaws (its orientation is each flaw's angle).
    std::optional<ModelSpec> flaw_joint;
    ProtocolDef protocol;
    OutputDef output;
    /// Where some keys were given ("file:line:col" or "--set ..."), for checks made after reading
    /// (check_runnable): "simulation.timestep".
    std::map<std::string, std::string> where;
    /// Values in range but implausible for rock (a likely unit slip), each naming its key and place.
    std::vector<std::string> warnings;
    /// [simulation] timestep_unchecked: a fixed timestep above the critical one is accepted.
    bool timestep_unchecked = false;
};

/// Checks after reading, before running, on the world built from the scenario (after its first
/// contact search): the critical timestep is finite and positive, and a fixed timestep is not above
/// it unless timestep_unchecked says so. Throws InputError naming the key and its place.
void check_runnable(World& world, const Scenario& scenario);

/// Reads and validates a scenario file, with command-line overrides ("contacts.bond.tensile_strength=25e6",
/// docs/scenario.md "Overrides") applied before. Throws InputError (file:line:col or the override, key,
/// what was expected).
Scenario read_scenario(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});
/// The same from text (tests, resumed runs); `file` is only used in messages.
Scenario parse_scenario(const std::string& text, const std::string& file, const std::vector<std::string>& overrides = {});

/// What identifies a run's input: FNV-1a of the scenario text and its overrides. A checkpoint continues
/// only the run of the same identity.
std::uint64_t scenario_identity(const Scenario& scenario);

/// The error located as the parser locates its own: "file:line:col: [table] key: message", at the key
/// in the file (or its override); a key left to its default is located at its table, or at the file.
InputError locate_key_error(const Scenario& scenario, const KeyedInputError& error);

}  // namespace creepdem
