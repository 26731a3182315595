#pragma once
// A synthetic rock specimen: the grains made by specimen genesis, saved so that a test series shares
// one specimen (as the paper does). Bonds are not stored: each test installs them at the contacts within
// its bond gap tolerance, which gives the same bonded pairs because positions are saved exactly.
//
// On disk a specimen is a CSV (`particles.csv`: id,x,y,radius,density,group, 17 significant digits so
// every double reads back bit-exactly) with a JSON side file (`<name>.json`: geometry and the genesis
// report). Both are written atomically.

#include <cstdint>
#include <memory>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "engine/world.hpp"

namespace creepdem {

struct Specimen {
    double thickness = 1.0;                           ///< out-of-plane thickness [m]
    double x_min = 0, y_min = 0, x_max = 0, y_max = 0; ///< genesis box [m]
    std::vector<std::uint32_t> id;
    std::vector<double> x, y, radius, density;        ///< [m], [m], [m], [kg/m^3]
    std::vector<std::uint32_t> group;
    nlohmann::json genesis;                           ///< how it was made (report, parameters)
    /// A specimen taken from a finished test (`[specimen] state`, docs/checkpoints.md "Branching"): the
    /// world as that test left it (World::save_state bytes), loaded over the rock when it is set up.
    std::shared_ptr<const std::string> world_state;

    std::size_t size() const { return x.size(); }
    double width() const { return x_max - x_min; }
    double height() const { return y_max - y_min; }
};

/// A specimen's CSV and JSON that do not belong together (load_specimen); obtain_specimen makes the
/// specimen again when it has the genesis to.
class SpecimenOutOfStep : public InputError {
public:
    using InputError::InputError;
};

/// Grains of `world` (all particles), with the box of the walls or of the particles' extent.
Specimen specimen_from_world(const World& world, double x_min, double y_min, double x_max, double y_max);
/// Adds the specimen's grains to `world` (keeping their ids); the world must have no particles yet.
void add_specimen_to_world(const Specimen& specimen, World& world);

/// Keeps the grains where keep[i] is true (one entry per grain; InputError otherwise), in their order.
void keep_grains(Specimen& specimen, const std::vector<bool>& keep);
/// The box becomes the grains' extent, so that platens placed on it touch the outermost grains.
void fit_box_to_grains(Specimen& specimen);
/// The grains wholly inside the largest disc centred in the box (the Brazilian disc), box fitted.
Specimen trimmed_to_disc(const Specimen& specimen);

/// Writes `csv` and `csv` with extension .json. Throws InputError on I/O failure.
void save_specimen(const Specimen& specimen, const std::filesystem::path& csv);
/// Reads a saved specimen; errors name the file, line and column.
Specimen load_specimen(const std::filesystem::path& csv);

}  // namespace creepdem
