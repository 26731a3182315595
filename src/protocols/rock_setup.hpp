#pragma once
// The set-up shared by the tests on a bonded specimen (uniaxial compression, multi-stage creep):
// the specimen's grains between two platens at the top and bottom of its genesis box (no side walls),
// contact models assigned (the Burger's Bonded Model when [contacts.creep] is given), flaws applied
// (flaws.hpp: open slots emptied, smooth joints across closed flaws), bonds installed, and the gauges that measure axial and lateral strain and axial stress.

#include <cstdint>
#include <optional>
#include <vector>

#include "engine/world.hpp"
#include "scenario/scenario.hpp"
#include "specimen/specimen.hpp"

namespace creepdem {

struct RockWorld {
    World world;
    std::uint32_t bottom = 0, top = 0;  ///< platen wall indices
    std::size_t bonds = 0;              ///< parallel bonds installed
    std::size_t creep_contacts = 0;     ///< contacts given the creep (Burgers) model
    std::size_t group2_grains = 0;      ///< grains in the creep group (R >= creep_group_radius)
    std::size_t flaw_removed_grains = 0;  ///< grains removed from open flaws' slots (flaws.hpp)
    std::size_t flaw_joint_contacts = 0;  ///< contacts given the smooth joint by closed flaws, at set-up
    std::vector<std::uint32_t> left, right;  ///< lateral gauge grains (within 2 R_max of each side)
    /// Side walls of a confined test (add_confining_walls), absent in an unconfined one.
    std::optional<std::uint32_t> left_wall, right_wall;
    double h0 = 0.0;                    ///< reference platen gap [m]
    double w0 = 0.0;                    ///< reference gauge width [m]
    double area = 0.0;                  ///< loaded section W0 t [m^2]

    explicit RockWorld(const WorldSettings& s) : world(s) {}
};

/// Builds the world; `viscosity_divisor` is the creep protocol's time scale k (1 for no scaling);
/// `side_walls`: with the two side walls of a confined test (add_confining_walls).
RockWorld make_rock_world(const Scenario& scenario, const Specimen& specimen, double viscosity_divisor = 1.0,
                          bool side_walls = false);

/// Two vertical side walls on the specimen's box (x_min and x_max), as tall as the platens are wide,
/// for a confining stress held by their servo (stages/lab_test.hpp, LabTest::set_confinement).
void add_confining_walls(RockWorld& rock);

/// Gauge readings (compression positive).
struct RockGauges {
    double axial_strain;    ///< (H0 - H)/H0
    double axial_stress;    ///< mean platen force / section [Pa]
    double lateral_strain;  ///< (W0 - W)/W0: compression positive like the axial strain (bulging < 0)
    double top_force;       ///< [N], > 0 in compression
    double bottom_force;    ///< [N], > 0 in compression
};
RockGauges read_gauges(const RockWorld& rock);
/// The axial stress alone (mean platen force / section) [Pa]: what read_gauges reports, without the
/// lateral gauge's means over the side grains (cheap enough for a per-step stop test).
double axial_stress(const RockWorld& rock);
/// Sets the references (H0, W0) to the current state (after relaxation).
void reset_gauges(RockWorld& rock);

}  // namespace creepdem
