#include "protocols/stages/strain_ramp.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace creepdem {

namespace {

// What the ramp's loop carries from step to step (a checkpoint saves it).
struct RampLoop {
    std::uint64_t start = 0;  // the world's step count at the stage's start
    StrainRampResult r;
};

}  // namespace

bool book_ramp_sample(StrainRampResult& r, const RockGauges& g, std::size_t cracks) {
    const double strain = g.axial_strain, stress = g.axial_stress;
    const bool new_peak = stress > r.peak_stress;
    if (new_peak) {
        r.peak_stress = stress;
        r.strain_at_peak = strain;
        r.cracks_at_peak = cracks;
    }
    if (stress > 0.2 * r.peak_stress && strain <= r.strain_at_peak) {
        const double mean = 0.5 * (g.top_force + g.bottom_force);
        const double imbalance = mean > 0.0 ? std::abs(g.top_force - g.bottom_force) / mean : 0.0;
        r.max_imbalance_pre_peak = std::max(r.max_imbalance_pre_peak, imbalance);
    }
    return new_peak;
}

std::optional<RampStop> ramp_stop_at(const StrainRamp& stage, const StrainRampResult& r, const RockGauges& g) {
    if (stage.stop_fraction > 0.0 && r.peak_stress > 0.0 && g.axial_strain > r.strain_at_peak &&
        g.axial_stress < stage.stop_fraction * r.peak_stress)
        return RampStop::PostPeak;
    if (g.axial_strain >= stage.max_strain) return RampStop::MaxStrain;
    return std::nullopt;
}

RampProgress ramp_progress(const StrainRamp& stage, const StrainRampResult& r, double strain, double stress) {
    const double of_max = std::clamp(strain / stage.max_strain, 0.0, 1.0);
    if (!(stage.stop_fraction > 0.0)) return {of_max, true};  // only max_strain ends it
    const double drop = r.peak_stress > 0.0 && strain > r.strain_at_peak
                            ? (r.peak_stress - stress) / ((1.0 - stage.stop_fraction) * r.peak_stress)
                            : 0.0;
    if (!(drop >= 0.05)) return {of_max, false};  // the peak may still be ahead
    const double end = std::min(stage.max_strain, r.strain_at_peak + (strain - r.strain_at_peak) / std::min(drop, 1.0));
    return {std::clamp(strain / end, 0.0, 1.0), true};
}

StrainRampResult strain_ramp(LabTest& test, const StrainRamp& stage, const RampObserver& observer) {
    if (auto done = test.replayed_result<StrainRampResult>()) return *done;
    RockWorld& rock = test.rock();
    World& world = rock.world;
    std::span<Wall> walls = world.walls();  // stable: no wall is added during a stage
    const std::uint64_t every = test.settings().history_every;
    const std::uint64_t snapshot_every = test.settings().snapshot_every;
    RampLoop loop;
    if (!test.resumed(loop)) {
        loop.r.first_row = test.last_row();
        loop.start = world.step_count();
    }
    StrainRampResult& r = loop.r;
    const std::uint64_t start = loop.start;
    const double v = stage.strain_rate * rock.h0 / 2.0;
    while (true) {
        test.step_boundary(loop);
        const std::uint64_t k = world.step_count() - start;
        if (stage.max_steps && k >= stage.max_steps) { r.stop = RampStop::StepLimit; break; }
        const double ramp =
            stage.ramp_steps ? std::min(1.0, static_cast<double>(k + 1) / static_cast<double>(stage.ramp_steps)) : 1.0;
        walls[rock.bottom].velocity = {0.0, v * ramp};
        walls[rock.top].velocity = {0.0, -v * ramp};
        test.step();
        if ((k + 1) % every == 0) {
            const RockGauges g = test.sample();
            const double strain = g.axial_strain, stress = g.axial_stress;
            const bool new_peak = book_ramp_sample(r, g, world.crack_counts().total());
            if (observer) observer({world, g, new_peak, r});
            const RampProgress at = ramp_progress(stage, r, strain, stress);
            test.progress(at.fraction,
                          fmt::format("strain {:.3g}% stress {:.3g} MPa cracks {}", 100 * strain, stress / 1e6,
                                      world.crack_counts().total()),
                          at.end_known);
            if (const auto stop = ramp_stop_at(stage, r, g)) {
                r.stop = *stop;
                break;
            }
        }
        if (snapshot_every && (k + 1) % snapshot_every == 0) test.snapshot();
    }
    walls[rock.bottom].velocity = walls[rock.top].velocity = {0.0, 0.0};
    r.steps = world.step_count() - start;
    test.sample();
    r.last_row = test.last_row();
    return test.completed(r);
}

}  // namespace creepdem
