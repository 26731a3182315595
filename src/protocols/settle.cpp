#include "protocols/settle.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/interrupt.hpp"

namespace creepdem {

int run_settle(const Scenario& scenario, World& world, const RecorderOptions& options) {
    const SettleProtocolDef& p = std::get<SettleProtocolDef>(scenario.protocol);
    RunRecorder rec(scenario, world, options);
    const std::uint64_t history_every = scenario.output.history_every;
    const std::uint64_t snapshot_every = scenario.output.snapshot_every;

    auto fraction_done = [&] {
        double f = 0.0;
        if (p.max_steps) f = std::max(f, static_cast<double>(world.step_count()) / static_cast<double>(p.max_steps));
        if (p.duration > 0.0) f = std::max(f, world.time() / p.duration);
        return std::min(f, 1.0);
    };
    std::string stop_reason;
    try {
        world.timestep();  // first contact search: the initial state is sampled with its contacts
        rec.sample(world);
        rec.snapshot(world);
        while (true) {
            if (p.max_steps && world.step_count() >= p.max_steps) { stop_reason = "max_steps"; break; }
            if (p.duration > 0.0 && world.time() >= p.duration) { stop_reason = "duration"; break; }
            if (interrupt_requested()) {  // no checkpoint for loose disks: the outputs so far, then stop
                rec.sample(world);
                rec.snapshot(world);
                rec.finish(world, "interrupted", {{"protocol", "settle"}, {"stop_reason", "interrupted"}},
                           fmt::format("stopped by a signal at step {} (a settle run keeps no checkpoint)", world.step_count()));
                throw Interrupted{world.step_count(), {}};
            }
            world.step();
            const std::uint64_t n = world.step_count();
            if (n % history_every == 0) {
                rec.sample(world);
                if (p.stop_unbalanced_ratio > 0.0 && world.time() >= p.min_duration &&
                    world.unbalanced_force_ratio() < p.stop_unbalanced_ratio) {
                    stop_reason = "equilibrium";
                    break;
                }
                rec.progress(fraction_done(), fmt::format("step {} t={:.4g} s", n, world.time()), true, world.step_count());
            }
            if (snapshot_every && n % snapshot_every == 0) rec.snapshot(world);
        }
    } catch (const SimulationError& e) {
        rec.sample(world);
        rec.finish(world, "failed", {{"stop_reason", "simulation error"}}, e.what());
        throw;
    }
    if (world.step_count() % history_every != 0) rec.sample(world);
    if (!snapshot_every || world.step_count() % snapshot_every != 0) rec.snapshot(world);
    nlohmann::json results = {{"protocol", "settle"},
                              {"stop_reason", stop_reason},
                              {"unbalanced_ratio", world.unbalanced_force_ratio()}};
    // A settle that ran out of time or steps before its own equilibrium target: its deposit is still
    // moving, which the user should know before building on it.
    const double ratio = world.unbalanced_force_ratio();
    if (stop_reason != "equilibrium" && p.stop_unbalanced_ratio > 0.0 && !(ratio < p.stop_unbalanced_ratio)) {
        const std::string now = std::isfinite(ratio) ? fmt::format("at {:.3g}", ratio)
                                                     : "infinite (grains pushed by gravity, no contact carrying force)";
        const std::string w = fmt::format(
            "the settle stopped on {} with the unbalanced ratio {}, above its target stop_unbalanced_ratio = {:g}: "
            "the assembly is not in equilibrium; raise {} (or the damping)",
            stop_reason, now, p.stop_unbalanced_ratio, stop_reason == "duration" ? "duration" : "max_steps");
        results["warnings"] = {w};
        std::fprintf(stderr, "warning: %s\n", w.c_str());
    }
    // Deposit height: the highest disk top, a number a user checks at a glance.
    const auto& pp = world.particles();
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < pp.size(); ++i) top = std::max(top, pp.y[i] + pp.radius[i]);
    if (pp.size()) results["top_of_particles_m"] = top;
    rec.finish(world, "completed", results);
    std::fprintf(stderr, "%s: %s after %llu steps (t = %.4g s); results in %s\n", scenario.name.c_str(),
                 stop_reason.c_str(), static_cast<unsigned long long>(world.step_count()), world.time(),
                 options.dir.string().c_str());
    return kExitOk;
}

}  // namespace creepdem
