#include "protocols/stages/stress_hold.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include <fmt/format.h>

namespace creepdem {

namespace {

// Least-squares slope of the last `count` samples of (t, e); 0 if fewer than 3.
double trailing_rate(std::span<const double> t, std::span<const double> e, std::size_t count) {
    const std::size_t n = t.size();
    if (n < 3) return 0.0;
    const std::size_t a = n > count ? n - count : 0;
    if (n - a < 3) return 0.0;
    double mt = 0.0, me = 0.0;
    for (std::size_t k = a; k < n; ++k) { mt += t[k]; me += e[k]; }
    mt /= static_cast<double>(n - a);
    me /= static_cast<double>(n - a);
    double num = 0.0, den = 0.0;
    for (std::size_t k = a; k < n; ++k) {
        num += (t[k] - mt) * (e[k] - me);
        den += (t[k] - mt) * (t[k] - mt);
    }
    return den > 0.0 ? num / den : 0.0;
}

// What the hold's loop carries from step to step (a checkpoint saves it).
struct HoldLoop {
    StressHoldResult r;
    std::vector<double> t, e, cracks;  // the stage's samples, from the row before it: time, strain, cracks
    std::size_t held_sample = 0;
    double t_start = 0.0;              // the world's time at the start [s]
    double min_rate = std::numeric_limits<double>::infinity();
    std::size_t bad_servo = 0, fast_samples = 0, cracks_when_fast = 0;
    std::uint64_t n = 0;               // steps of the stage

    template <class Archive>
    void serialize(Archive& a) {
        a(r, t, e, cracks);
        raw_all(a, held_sample, t_start, min_rate, bad_servo, fast_samples, cracks_when_fast, n);
    }
};

}  // namespace

StressHoldResult stress_hold(LabTest& test, const StressHold& stage) {
    if (auto done = test.replayed_result<StressHoldResult>()) return *done;
    RockWorld& rock = test.rock();
    World& world = rock.world;
    const std::size_t w = stage.rate_window;
    const std::uint64_t every = test.settings().history_every;
    const double k = test.settings().time_scale;
    std::span<Wall> walls = world.walls();
    HoldLoop loop;
    if (!test.resumed(loop)) {
        walls[rock.bottom].velocity = {0.0, 0.0};
        test.begin_load_stage(stage.stress);
        CreepStageRecord& st = loop.r.record;
        st.index = static_cast<std::size_t>(test.stage_number());
        st.stress = stage.stress;
        st.duration = stage.duration;
        st.first_row = test.last_row();
        st.cracks_before = world.crack_counts().total();
        st.start_time = test.physical_time();
        const LabTest::LastSample& before = test.last_sample();
        loop.t = {before.physical_time};
        loop.e = {before.gauges.axial_strain};
        loop.cracks = {static_cast<double>(before.cracks)};
        loop.t_start = world.time();
    }
    StressHoldResult& r = loop.r;
    CreepStageRecord& st = r.record;
    auto fail = [&](CreepFailureKind kind, std::string reason) {
        r.stop = HoldStop::Failure;
        r.failure = CreepFailure{kind, std::move(reason), test.stage_number(), test.physical_time()};
    };
    std::vector<double>& t = loop.t;
    std::vector<double>& e = loop.e;
    std::vector<double>& cracks = loop.cracks;
    std::size_t& held_sample = loop.held_sample;
    const double t_start = loop.t_start, t_end = t_start + stage.duration / k;
    double& min_rate = loop.min_rate;
    std::size_t &bad_servo = loop.bad_servo, &fast_samples = loop.fast_samples, &cracks_when_fast = loop.cracks_when_fast;
    std::uint64_t& n = loop.n;
    while (world.time() < t_end && r.stop == HoldStop::Done) {
        test.step_boundary(loop);
        if (stage.stop_at_world_step && world.step_count() >= stage.stop_at_world_step) {
            r.stop = HoldStop::StepLimit;
            break;
        }
        test.servo_top_platen(stage.stress, stage.servo);
        test.step();
        if (++n % every != 0) continue;
        const double rate = trailing_rate(t, e, 2 * w + 1);  // per physical second, before this sample
        test.set_value("strain_rate", rate);
        const RockGauges g = test.sample();
        t.push_back(test.last_sample().physical_time);
        e.push_back(g.axial_strain);
        cracks.push_back(static_cast<double>(test.last_sample().cracks));
        const double err = std::abs(g.top_force / rock.area - stage.stress) / stage.stress;
        if (!st.held && err < stage.hold_tolerance) {
            st.held = true;
            st.held_row = test.last_row();
            held_sample = t.size() - 1;
        }
        test.progress((world.time() - t_start) / (t_end - t_start),
                      fmt::format("stage {} ({:.3g} MPa) {:.3g} h strain {:.4g}% cracks {}", st.index, stage.stress / 1e6,
                                  test.physical_time() / 3600.0, 100 * g.axial_strain, world.crack_counts().total()));
        if (g.axial_strain >= stage.failure_strain) {
            fail(CreepFailureKind::FailureStrain, fmt::format("axial strain reached failure_strain = {:g}", stage.failure_strain));
        } else if (st.held && t.size() > held_sample + 2 * w) {
            if (rate > 0.0) min_rate = std::min(min_rate, rate);
            const bool cracking = cracks.back() > cracks[cracks.size() - 1 - w];
            // Scale-free floor: a rate that adds 0.1 % of the stage's instantaneous strain per stage
            // duration is "no creep"; a noisy near-zero minimum must not make every wobble a runaway.
            const double held_strain = e[held_sample] - e.front();
            const double floor_rate = 1e-3 * std::abs(held_strain) / st.duration;
            const double reference = std::max(min_rate, floor_rate);
            // One bond break is a strain jump, which lifts the windowed slope for one window
            // (2w+1 samples); accelerated creep keeps the rate up for longer than that.
            const bool fast = std::isfinite(min_rate) && rate > stage.failure_rate_factor * reference;
            fast_samples = fast ? fast_samples + 1 : 0;
            if (fast_samples == 1) cracks_when_fast = world.crack_counts().total();
            if (fast_samples > 3 * w && cracking && world.crack_counts().total() > cracks_when_fast) {
                fail(CreepFailureKind::AcceleratedCreep,
                     fmt::format("accelerated creep: strain rate {:.3g} 1/s is {:.0f}x the stage minimum {:.3g} 1/s and "
                                 "bonds keep breaking", rate, rate / reference, reference));
            }
            bad_servo = err > 0.2 ? bad_servo + 1 : 0;
            if (bad_servo > 3 * w) fail(CreepFailureKind::ServoLost, "the servo cannot hold the stress (error > 20%)");
        }
    }
    walls[rock.top].velocity = {0.0, 0.0};
    test.sample_if_new();
    st.last_row = test.last_row();
    st.cracks_after = world.crack_counts().total();
    if (!st.held) st.held_row = st.first_row;
    return test.completed(r);
}

}  // namespace creepdem
