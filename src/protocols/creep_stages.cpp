#include "protocols/creep_stages.hpp"

#include <algorithm>
#include <cmath>

namespace creepdem {

std::string StagePhases::describe() const {
    std::string s;
    auto add = [&](const char* p) { s += s.empty() ? p : std::string("+") + p; };
    if (attenuated) add("attenuated");
    if (steady) add("steady");
    if (accelerated) add("accelerated");
    return s.empty() ? "none" : s;
}

std::vector<double> windowed_rate(std::span<const double> t, std::span<const double> e, std::size_t w) {
    const std::size_t n = t.size();
    std::vector<double> rate(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t a = k >= w ? k - w : 0, b = std::min(n - 1, k + w);
        if (b <= a) continue;
        // Least-squares slope over the window.
        double mt = 0.0, me = 0.0;
        for (std::size_t j = a; j <= b; ++j) { mt += t[j]; me += e[j]; }
        const double m = static_cast<double>(b - a + 1);
        mt /= m;
        me /= m;
        double num = 0.0, den = 0.0;
        for (std::size_t j = a; j <= b; ++j) {
            num += (t[j] - mt) * (e[j] - me);
            den += (t[j] - mt) * (t[j] - mt);
        }
        rate[k] = den > 0.0 ? num / den : 0.0;
    }
    return rate;
}

std::size_t settled_index(std::span<const double> e, std::size_t held, std::size_t window) {
    const std::size_t n = e.size();
    if (held + 1 >= n) return held;
    const std::size_t peak_end = std::min(n - 1, held + 2 * window + 1), search_end = std::min(n - 1, held + 4 * window + 2);
    std::size_t peak = held;  // the first maximum from the held sample on
    while (peak < peak_end && e[peak + 1] >= e[peak]) ++peak;
    if (peak >= peak_end) return held;  // still rising: creep, no overshoot
    std::size_t low = peak;             // the minimum after it
    while (low < search_end && e[low + 1] < e[low]) ++low;
    const double rise = e[peak] - e[held], drop = e[peak] - e[low];
    // A fall of at least half the rise, and above 1e-4 of the step's strain (not sampling noise).
    return drop >= 0.5 * rise && drop > 1e-4 * std::abs(e[held] - e[0]) ? low : held;
}

StageAnalysis analyse_stage(std::span<const double> t, std::span<const double> e, std::size_t held,
                            const StageAnalysisOptions& o) {
    StageAnalysis r;
    const std::size_t n = t.size();
    if (n == 0) return r;
    held = std::min(held, n - 1);
    if (o.load_step_overshoots) held = settled_index(e, held, o.window);
    r.settled_index = held;
    r.instantaneous_strain = e[held] - e[0];
    r.creep_strain = e[n - 1] - e[held];
    const auto ts = t.subspan(held), es = e.subspan(held);
    if (ts.size() < 3) return r;
    const std::vector<double> rate = windowed_rate(ts, es, o.window);
    // Ignore the window's edges where the slope uses fewer samples.
    const std::size_t lo = std::min(o.window, rate.size() - 1), hi = rate.size() > o.window ? rate.size() - 1 - o.window / 2 : rate.size() - 1;
    double min_rate = rate[lo];
    std::size_t min_at = lo;
    for (std::size_t k = lo; k <= hi; ++k)
        if (rate[k] < min_rate) { min_rate = rate[k]; min_at = k; }
    r.min_strain_rate = min_rate;
    r.final_strain_rate = rate[hi];
    const double start_rate = rate[lo];
    r.phases.attenuated = start_rate > 0.0 && start_rate > o.decay * std::max(min_rate, 0.0);
    // Steady: a run of samples (>= 1/4 of the stage) within the band around the median of the last half.
    std::vector<double> late(rate.begin() + static_cast<std::ptrdiff_t>((lo + hi) / 2), rate.begin() + static_cast<std::ptrdiff_t>(hi) + 1);
    if (!late.empty()) {
        std::nth_element(late.begin(), late.begin() + static_cast<std::ptrdiff_t>(late.size() / 2), late.end());
        const double median = late[late.size() / 2];
        std::size_t run = 0, best = 0;
        for (std::size_t k = lo; k <= hi; ++k) {
            const bool in = median > 0.0 && std::abs(rate[k] - median) <= o.steady_band * median;
            run = in ? run + 1 : 0;
            best = std::max(best, run);
        }
        r.phases.steady = best * 4 >= (hi - lo + 1);
    }
    const bool rising = hi > min_at && rate[hi] > rate[hi - 1 > min_at ? hi - 1 : min_at];
    r.phases.accelerated = min_rate > 0.0 ? (rate[hi] > o.accel * min_rate && rising) : (rate[hi] > 0.0 && rising && min_at < hi);
    return r;
}

}  // namespace creepdem
