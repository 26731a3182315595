#include "protocols/brazilian.hpp"

#include <cstdio>
#include <numbers>

#include <fmt/format.h>

#include "analysis/run_crack_pattern.hpp"
#include "core/error.hpp"
#include "io/plot.hpp"
#include "protocols/rock_setup.hpp"
#include "protocols/stages/relax.hpp"
#include "protocols/stages/strain_ramp.hpp"
#include "record/world_pictures.hpp"

namespace creepdem {

namespace {

// Platen force against platen displacement, with the crack count on the second axis.
void write_force_displacement_png(const HistoryTable& h, double area, double height, const std::string& title,
                                  const std::filesystem::path& file) {
    LinePlot plot;
    plot.title = title;
    plot.x_label = "platen displacement [mm]";
    plot.y_label = "platen force [kN/m]";
    plot.y2_label = "cracks [-]";
    plot.key_position = "left top";
    Series force, cracks;
    force.label = "platen force per unit thickness";
    cracks.label = "cracks";
    const auto e = h.column("axial_strain"), s = h.column("axial_stress"), c = h.column("cracks");
    for (std::size_t k = 0; k < h.num_rows(); ++k) {
        force.x.push_back(1e3 * e[k] * height);
        force.y.push_back(s[k] * area / 1e3);
        cracks.x.push_back(1e3 * e[k] * height);
        cracks.y.push_back(c[k]);
    }
    cracks.on_y2 = true;
    cracks.color = "#d62728";
    cracks.dash_type = 2;
    force.color = "black";
    plot.series = {force, cracks};
    render_png(plot, file);
}

}  // namespace

int run_brazilian(const Scenario& sc, const Specimen& rectangle, const RecorderOptions& options) {
    const auto& p = std::get<BrazilianProtocolDef>(sc.protocol);
    const Specimen disc = trimmed_to_disc(rectangle);
    RockWorld rock = make_rock_world(sc, disc);
    World& world = rock.world;
    LabTest test(rock, sc, options, {"axial_strain", "axial_stress", "cracks_tension", "cracks_shear", "cracks"},
                 {sc.output.history_every, sc.output.snapshot_every, 1.0, sc.output.vtk_frames});
    RelaxResult relaxed;
    StrainRampResult ramp;
    try {
        test.sample();
        test.snapshot();
        relaxed = relax(test, {p.relax_ratio, p.relax_max_steps});
        if (test.pictures()) write_world_pictures(world, options.dir / "pictures", "initial", sc.name + ": initial disc");
        test.sample();
        ramp = strain_ramp(test, {p.strain_rate, p.ramp_steps, p.max_strain, p.stop_fraction, p.max_steps});
    } catch (const SimulationError& e) {
        test.recorder().finish(world, "failed", {{"protocol", "brazilian"}}, e.what());
        throw;
    }
    test.snapshot();
    const double diameter = disc.width(), thickness = sc.world.thickness;
    const double peak_force = ramp.peak_stress * rock.area;  // the gauge's stress is the mean platen force / (D t)
    const double sigma_t = 2.0 * peak_force / (std::numbers::pi * diameter * thickness);
    const auto counts = world.crack_counts();
    std::vector<std::string> warnings;
    if (ramp.stop != RampStop::PostPeak)
        warnings.push_back("the disc did not fail before the test stopped: raise [protocol] max_strain or max_steps");
    if (counts.shear > counts.tension)
        warnings.push_back("more shear than tension cracks: the disc may have been crushed at the platens rather than "
                           "split (a low bond cohesion, or platens without friction)");
    nlohmann::json results = {{"protocol", "brazilian"},
                              {"stop_reason", ramp.stop == RampStop::PostPeak ? "post_peak"
                                              : ramp.stop == RampStop::MaxStrain ? "max_strain"
                                              : ramp.stop == RampStop::Cascade   ? "runaway_cascade" : "max_steps"},
                              {"disc_diameter_m", diameter},
                              {"disc_grains", disc.size()},
                              {"bonds_installed", rock.bonds},
                              {"relaxation_steps", relaxed.steps},
                              {"peak_force_N", peak_force},
                              {"indirect_tensile_strength_Pa", sigma_t},
                              {"indirect_tensile_strength_method", "2 F / (pi D t), F the peak platen force"},
                              {"displacement_at_peak_m", ramp.strain_at_peak * rock.h0},
                              {"cracks_at_peak", ramp.cracks_at_peak},
                              {"strain_rate_per_s", p.strain_rate},
                              {"warnings", warnings}};
    add_crack_counts(results, counts);
    results["crack_pattern"] = analysis::analyse_run_cracks(world, sc.flaws, test.history(), ramp.first_row + 1, true,
                                                            options.dir, sc.name + ": crack orientations");
    for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (options.pictures)
        write_world_pictures(world, options.dir / "pictures", "final",
                             fmt::format("{}: final, {} tension / {} shear cracks", sc.name, counts.tension, counts.shear));
    test.recorder().finish(world, "completed", results);
    write_force_displacement_png(test.history(), rock.area, rock.h0,
                                 fmt::format("{}: Brazilian test (sigma_t {:.3g} MPa)", sc.name, sigma_t / 1e6),
                                 options.dir / "force_displacement.png");
    std::fprintf(stderr, "%s: indirect tensile strength %.4g MPa (peak force %.4g kN per m of thickness), cracks %zu tension / "
                 "%zu shear; results in %s\n",
                 sc.name.c_str(), sigma_t / 1e6, peak_force / thickness / 1e3, counts.tension, counts.shear,
                 options.dir.string().c_str());
    return kExitOk;
}

}  // namespace creepdem
