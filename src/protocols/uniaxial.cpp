#include "protocols/uniaxial.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/run_crack_pattern.hpp"
#include "core/error.hpp"
#include "io/plot.hpp"
#include "protocols/flaws.hpp"
#include "protocols/rock_setup.hpp"
#include "protocols/stages/consolidate.hpp"
#include "protocols/stages/physical_time_creep.hpp"
#include "protocols/stages/relax.hpp"
#include "protocols/stages/strain_ramp.hpp"
#include "record/world_pictures.hpp"

namespace creepdem {

UniaxialResults analyse_uniaxial(std::span<const double> strain, std::span<const double> stress,
                                 std::span<const double> lateral, std::span<const double> cracks) {
    UniaxialResults r;
    if (stress.empty()) return r;
    const auto peak = static_cast<std::size_t>(std::max_element(stress.begin(), stress.end()) - stress.begin());
    r.ucs = stress[peak];
    r.strain_at_peak = strain[peak];
    r.cracks_at_peak = static_cast<std::size_t>(cracks[peak]);
    // Secant at 50 % of the peak (E50): first pre-peak sample at or above half the peak, interpolated
    // linearly with the previous sample to the exact half-peak stress.
    const double half = 0.5 * r.ucs;
    for (std::size_t k = 1; k <= peak; ++k) {
        if (stress[k] >= half) {
            const double f = stress[k] > stress[k - 1] ? (half - stress[k - 1]) / (stress[k] - stress[k - 1]) : 1.0;
            const double e = strain[k - 1] + f * (strain[k] - strain[k - 1]);
            const double l = lateral[k - 1] + f * (lateral[k] - lateral[k - 1]);
            if (e > 0.0) {
                r.young_modulus = half / e;
                r.poisson_ratio = -l / e;
            }
            break;
        }
    }
    // Crack initiation: the stress when the crack count first exceeds 1 % of the count at the peak
    // (at least one crack), a reproducible version of Potyondy & Cundall's "onset of cracking".
    const double threshold = std::max(1.0, 0.01 * static_cast<double>(r.cracks_at_peak));
    for (std::size_t k = 0; k <= peak; ++k) {
        if (cracks[k] >= threshold) {
            r.crack_initiation_stress = stress[k];
            break;
        }
    }
    return r;
}

std::vector<std::string> uniaxial_suspicions(const UniaxialResults& r, std::size_t bonds, std::size_t cracks) {
    std::vector<std::string> out;
    if (r.young_modulus > 0.0 && (r.poisson_ratio < -1.0 || r.poisson_ratio > 0.5))
        out.push_back(fmt::format("Poisson's ratio {:.3g} is outside [-1, 0.5], the range of an isotropic elastic solid", r.poisson_ratio));
    if (bonds > 0 && cracks >= bonds) out.push_back(fmt::format("all {} bonds broke", bonds));
    else if (bonds > 0 && 2 * r.cracks_at_peak > bonds)
        out.push_back(fmt::format("{} of the {} bonds had broken before the peak (more than half): check the bond strengths' "
                                  "units (Pa)", r.cracks_at_peak, bonds));
    return out;
}

namespace {

// Copies of the world for the crack-initiation pictures: the state at the first sample whose crack
// count reaches the summary's threshold T = max(1, 1 % of the cracks at peak), which is known only
// after the run. Copies are kept at the first samples reaching the counts of a ladder (1, 2, ..., 10,
// then x 1.25), from the lowest T still possible (1 % of the cracks at the running peak) to the highest
// (1 % of the bonds); the picture is the first copy with >= T cracks: exactly the initiation sample
// while T <= 10, else the first sample past the next rung.
class CrackInitiationCopies {
public:
    explicit CrackInitiationCopies(std::size_t bonds) : highest_threshold_(std::max(1.0, 0.01 * static_cast<double>(bonds))) {}

    /// At a history sample: `cracks_at_running_peak` the crack count at the highest stress so far.
    void observe(const World& world, double stress, std::size_t cracks_at_running_peak) {
        const std::size_t c = world.crack_counts().total();
        if (c >= next_rung_ && static_cast<double>(next_rung_) < highest_threshold_ + 1.0) {
            copies_.push_back({c, stress, world});
            while (next_rung_ <= c) next_rung_ = next_rung_ < 10 ? next_rung_ + 1 : next_rung_ * 5 / 4;
        }
        const double lowest = std::max(1.0, 0.01 * static_cast<double>(cracks_at_running_peak));
        std::erase_if(copies_, [&](const Copy& copy) { return static_cast<double>(copy.cracks) < lowest; });
    }

    struct Copy {
        std::size_t cracks;
        double stress;  ///< axial stress at the sample [Pa]
        World world;
    };
    /// The first copy with at least `threshold` cracks, or null.
    Copy* first_with(double threshold) {
        const auto it = std::find_if(copies_.begin(), copies_.end(),
                                     [&](const Copy& copy) { return static_cast<double>(copy.cracks) >= threshold; });
        return it == copies_.end() ? nullptr : &*it;
    }

    /// Checkpoints: the copies with their worlds (loaded over copies of `like`, which has the contact rule).
    void save(OutArchive& a) const {
        std::uint64_t n = copies_.size();
        raw_all(a, highest_threshold_, next_rung_, n);
        for (const Copy& c : copies_) {
            raw_all(a, c.cracks, c.stress);
            c.world.save_state(a);
        }
    }
    void load(InArchive& a, const World& like) {
        std::uint64_t n = 0;
        raw_all(a, highest_threshold_, next_rung_, n);
        copies_.clear();
        for (std::uint64_t k = 0; k < n; ++k) {
            Copy c{0, 0.0, like};
            raw_all(a, c.cracks, c.stress);
            c.world.load_state(a);
            copies_.push_back(std::move(c));
        }
    }

private:
    double highest_threshold_;
    std::size_t next_rung_ = 1;
    std::vector<Copy> copies_;
};

// Stress-strain plot with the crack counts on the second axis.
void write_stress_strain_png(const HistoryTable& h, const std::string& title, const std::filesystem::path& file) {
    LinePlot plot;
    plot.title = title;
    plot.x_label = "axial strain [%]";
    plot.y_label = "axial stress [MPa]";
    plot.y2_label = "cracks [-]";
    plot.key_position = "left top";
    Series stress, tension, shear;
    stress.label = "axial stress";
    tension.label = "tension cracks";
    shear.label = "shear cracks";
    const auto e = h.column("axial_strain"), s = h.column("axial_stress"), ct = h.column("cracks_tension"),
               cs = h.column("cracks_shear");
    for (std::size_t k = 0; k < h.num_rows(); ++k) {
        stress.x.push_back(100 * e[k]);
        stress.y.push_back(s[k] / 1e6);
        tension.x.push_back(100 * e[k]);
        tension.y.push_back(ct[k]);
        shear.x.push_back(100 * e[k]);
        shear.y.push_back(cs[k]);
    }
    tension.on_y2 = shear.on_y2 = true;
    tension.color = "#d62728";
    shear.color = "#1f77b4";
    stress.color = "black";
    tension.dash_type = shear.dash_type = 2;
    plot.series = {stress, tension, shear};
    render_png(plot, file);
}

const char* ramp_stop_text(RampStop stop) {
    switch (stop) {
        case RampStop::PostPeak: return "post_peak";
        case RampStop::MaxStrain: return "max_strain";
        case RampStop::StepLimit: return "max_steps";
        case RampStop::Cascade: return "runaway_cascade";
    }
    return "max_steps";
}

}  // namespace

UniaxialReport report_uniaxial(LabTest& test, const Scenario& sc, const RelaxResult& relaxed, const StrainRampResult& ramp,
                               double strain_rate, double imbalance_warning) {
    const HistoryTable& h = test.history();
    const World& world = test.world();
    const RockWorld& rock = test.rock();
    UniaxialReport report;
    std::vector<std::string>& warnings = report.warnings;
    // Analyse the loading part only: the ramp's rows, after the relaxed state's row.
    const std::size_t first = ramp.first_row + 1;
    auto tail = [&](const char* c) { return h.column(c).subspan(std::min(first, h.num_rows())); };
    const UniaxialResults r = report.analysis = analyse_uniaxial(tail("axial_strain"), tail("axial_stress"), tail("lateral_strain"), tail("cracks"));
    const double worst_imbalance = ramp.max_imbalance_pre_peak;
    if (worst_imbalance > imbalance_warning) {
        warnings.push_back(fmt::format(
            "the platen forces differed by up to {:.0f}% before the peak: the loading is too fast to be "
            "quasi-static; lower [protocol] strain_rate", 100 * worst_imbalance));
    }
    const auto counts = world.crack_counts();
    nlohmann::json& results = report.results;
    results = {
        {"protocol", "uniaxial"},
        {"stop_reason", ramp_stop_text(ramp.stop)},
        {"bonds_installed", rock.bonds},
        {"creep_contacts", rock.creep_contacts},
        {"relaxation_steps", relaxed.steps},
        {"ucs_Pa", r.ucs},
        {"strain_at_peak", r.strain_at_peak},
        {"young_modulus_Pa", r.young_modulus},
        {"young_modulus_method", "secant at 50% of the peak stress (E50), axial strain from the platen gap"},
        {"poisson_ratio", r.poisson_ratio},
        {"poisson_ratio_method", "-lateral/axial strain at 50% of the peak; lateral strain from the mean x of the grains within 2 R_max of each side"},
        {"crack_initiation_stress_Pa", r.crack_initiation_stress},
        {"crack_initiation_method", "stress when the crack count first exceeds 1% of the count at peak (at least 1)"},
        {"flaws", sc.flaws.size()},
        {"flaw_removed_grains", rock.flaw_removed_grains},
        {"flaw_joint_contacts", rock.flaw_joint_contacts},
        {"cracks_at_peak", r.cracks_at_peak},
        {"strain_rate_per_s", strain_rate},
        {"max_platen_imbalance_pre_peak", worst_imbalance},
        {"warnings", warnings}};
    add_crack_counts(results, counts);
    // Clusters, orientations, wing cracks at the flaw tips (docs/crack-pattern.md); rows from `first` on.
    results["crack_pattern"] =
        analysis::analyse_run_cracks(world, sc.flaws, h, first, true, test.options().dir, sc.name + ": crack orientations");
    return report;
}

int run_uniaxial(const Scenario& sc, const Specimen& sp, const RecorderOptions& options) {
    const auto& p = std::get<UniaxialProtocolDef>(sc.protocol);
    RockWorld rock = make_rock_world(sc, sp, 1.0, p.confining_stress > 0.0);
    World& world = rock.world;
    const std::size_t bonds = rock.bonds;
    const bool physical_time = p.solver == "implicit";
    std::vector<std::string> columns = {"axial_strain", "axial_stress", "lateral_strain", "cracks_tension", "cracks_shear",
                                        "cracks", "platen_imbalance"};
    if (physical_time) columns.insert(columns.end(), {"physical_time", "step_h", "relaxation_cycles"});
    LabTest test(rock, sc, options, columns, {sc.output.history_every, sc.output.snapshot_every, 1.0, sc.output.vtk_frames});
    std::optional<PhysicalTimeCreep> solver;  // the loading in physical time (solver = "implicit")
    RunRecorder& rec = test.recorder();
    RelaxResult relaxed;
    StrainRampResult ramp;
    std::uint64_t consolidation_steps = 0;
    std::optional<World> at_peak;
    CrackInitiationCopies initiation(bonds);
    const std::vector<PictureSegment> flaw_lines = flaw_picture_segments(sc.flaws);
    std::vector<double> ref_x, ref_y;
    // What the composition keeps beside the stages, for a resumed run (stages/lab_test.hpp).
    test.keep(ref_x);
    test.keep(ref_y);
    test.keep(
        [&](OutArchive& a) {
            bool peak = at_peak.has_value();
            a(peak);
            if (peak) at_peak->save_state(a);
            initiation.save(a);
        },
        [&](InArchive& a) {
            bool peak = false;
            a(peak);
            at_peak.reset();
            if (peak) {
                at_peak.emplace(world);
                at_peak->load_state(a);
            }
            initiation.load(a, world);
        });
    try {
        // 1. Relax with the platens held: the locked-in genesis stress redistributes without side walls.
        test.sample();
        test.snapshot();
        relaxed = relax(test, {p.relax_ratio, p.relax_max_steps});
        ref_x = world.particles().x;
        ref_y = world.particles().y;
        if (test.pictures()) {
            write_world_pictures(world, options.dir / "pictures", "initial", sc.name + ": initial", nullptr, flaw_lines);
        }
        if (p.confining_stress > 0.0) consolidation_steps = consolidate(test, {p.confining_stress}).steps;  // triaxial
        test.sample();
        // 2. Load at constant strain rate; the peak and the crack-initiation state are kept for pictures.
        const StrainRamp loading{p.strain_rate, p.ramp_steps, p.max_strain, p.stop_fraction, p.max_steps};
        const RampObserver keep_pictures = [&](const RampSample& s) {
            if (!options.pictures) return;
            if (s.new_peak) at_peak = s.world;  // pictures of the peak are drawn after the run
            initiation.observe(s.world, s.gauges.axial_stress, s.so_far.cracks_at_peak);
        };
        if (physical_time) {
            PhysicalTimeSettings settings;
            settings.equilibrium_tolerance = p.equilibrium_tolerance;
            settings.max_relaxation_cycles = p.max_relaxation_cycles;
            settings.max_cascade_cycles = p.max_cascade_cycles;
            world.set_time(0.0);  // physical time from the start of the loading
            solver.emplace(test, settings);  // checks the problem is quasi-static (InputError otherwise)
            test.keep(*solver);
            ramp = solver->strain_ramp(loading, {p.strain_increment, p.event_strain_tolerance}, keep_pictures);
        } else {
            ramp = strain_ramp(test, loading, keep_pictures);
        }
    } catch (const SimulationError& e) {
        rec.finish(world, "failed", {{"protocol", "uniaxial"}}, e.what());
        throw;
    }
    test.snapshot();
    const std::string stop_reason = ramp_stop_text(ramp.stop);

    UniaxialReport report = report_uniaxial(test, sc, relaxed, ramp, p.strain_rate, p.imbalance_warning);
    if (solver) {
        report.results["solver"] = p.solver;
        report.results["physical_time_s"] = solver->time();
        report.results["loading_steps"] = ramp.steps;
        report.results["rejected_steps"] = solver->rejected_steps();
        report.results["relaxation_cycles"] = solver->total_cycles();
        report.results["shortest_viscous_time_s"] = solver->shortest_viscous_time();
        report.results["wave_transit_time_s"] = solver->wave_transit_time();
        report.results["bond_failure_events"] = solver->events().size();
    }
    if (p.confining_stress > 0.0) {
        report.results["confining_stress_Pa"] = p.confining_stress;
        report.results["consolidation_steps"] = consolidation_steps;
        report.results["deviatoric_peak_stress_Pa"] = report.analysis.ucs - p.confining_stress;
        report.results["ucs_meaning"] = "peak axial stress sigma_1 under the confining stress (triaxial strength)";
    }
    const UniaxialResults& r = report.analysis;
    const std::vector<std::string>& warnings = report.warnings;
    const HistoryTable& h = rec.history();
    const auto counts = world.crack_counts();
    for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (options.pictures) {
        const PictureReference ref{ref_x, ref_y};
        const double threshold = std::max(1.0, 0.01 * static_cast<double>(r.cracks_at_peak));
        if (auto* init = initiation.first_with(threshold)) {
            write_world_pictures(init->world, options.dir / "pictures", "initiation",
                                 fmt::format("{}: crack initiation, {:.3g} MPa, {} cracks", sc.name, init->stress / 1e6,
                                             init->cracks),
                                 &ref, flaw_lines);
        }
        if (at_peak) {
            write_world_pictures(*at_peak, options.dir / "pictures", "peak",
                                 fmt::format("{}: peak, {:.3g} MPa, {} cracks", sc.name, r.ucs / 1e6, r.cracks_at_peak), &ref,
                                 flaw_lines);
        }
        write_world_pictures(world, options.dir / "pictures", "final",
                             fmt::format("{}: final, {} tension / {} shear cracks", sc.name, counts.tension, counts.shear), &ref,
                             flaw_lines);
    }
    for (const std::string& reason : uniaxial_suspicions(r, bonds, counts.total())) rec.mark_suspect(reason);
    rec.finish(world, "completed", report.results);

    write_stress_strain_png(h, fmt::format("{}: uniaxial compression (UCS {:.3g} MPa, E50 {:.3g} GPa)", sc.name, r.ucs / 1e6,
                                           r.young_modulus / 1e9),
                            options.dir / "stress_strain.png");

    std::fprintf(stderr, "%s: %s; UCS %.4g MPa at strain %.4g%%, E50 %.4g GPa, nu %.3f, cracks %zu tension / %zu shear; results in %s\n",
                 sc.name.c_str(), stop_reason.c_str(), r.ucs / 1e6, 100 * r.strain_at_peak, r.young_modulus / 1e9,
                 r.poisson_ratio, counts.tension, counts.shear, options.dir.string().c_str());
    return kExitOk;
}

}  // namespace creepdem
