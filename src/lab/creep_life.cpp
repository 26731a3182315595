#include "lab/creep_life.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/plot.hpp"
#include "io/text_file.hpp"

namespace creepdem {

CreepLifeFit fit_creep_life(const std::vector<CreepLifePoint>& points) {
    // Ordinary least squares of y = ln t_f on x = r: y = c0 - b x (Press et al., Numerical Recipes §15.2).
    std::vector<double> x, y;
    for (const CreepLifePoint& p : points) {
        if (p.failed && p.time_to_failure > 0.0 && !p.immediate) {
            x.push_back(p.stress_ratio);
            y.push_back(std::log(p.time_to_failure));
        }
    }
    CreepLifeFit fit;
    fit.points = x.size();
    if (std::set<double>(x.begin(), x.end()).size() < 2) return fit;
    const double n = static_cast<double>(x.size());
    double mx = 0.0, my = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) {
        mx += x[k] / n;
        my += y[k] / n;
    }
    double sxx = 0.0, sxy = 0.0, syy = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) {
        sxx += (x[k] - mx) * (x[k] - mx);
        sxy += (x[k] - mx) * (y[k] - my);
        syy += (y[k] - my) * (y[k] - my);
    }
    const double slope = sxy / sxx;
    fit.ok = true;
    fit.b = -slope;
    fit.a = std::exp(my - slope * mx);
    fit.r_squared = syy > 0.0 ? sxy * sxy / (sxx * syy) : 1.0;
    return fit;
}

namespace {

const nlohmann::json& need(const nlohmann::json& j, const char* key, const std::filesystem::path& run, const char* what) {
    const auto it = j.find(key);
    if (it == j.end() || it->is_null())
        throw InputError(fmt::format("{}: summary.json has no {} ({})", run.string(), key, what));
    return *it;
}

}  // namespace

CreepLifePoint read_creep_life_point(const std::filesystem::path& run) {
    const std::filesystem::path file = run / "summary.json";
    if (!std::filesystem::exists(file)) throw InputError(fmt::format("{}: no summary.json (not a run folder)", run.string()));
    const nlohmann::json s = nlohmann::json::parse(read_text_file(file), nullptr, false);
    if (s.is_discarded()) throw InputError(fmt::format("{}: summary.json is not valid JSON", file.string()));
    if (s.value("status", "") != "completed")
        throw InputError(fmt::format("{}: the run is '{}', not completed", run.string(), s.value("status", "?")));
    const nlohmann::json& r = need(s, "results", run, "a completed run has them");
    if (r.value("protocol", "") != "creep") throw InputError(fmt::format("{}: not a creep test", run.string()));
    const nlohmann::json& stages = need(r, "stages", run, "a creep test has them");
    if (stages.size() != 1)
        throw InputError(fmt::format("{}: a creep-life point is a test of one stage; this one has {}", run.string(), stages.size()));
    const nlohmann::json& strength = need(r, "strength", run, "the test must be given by [protocol] stress_ratios");
    CreepLifePoint p;
    p.run = run.string();
    p.stress_ratio = need(stages[0], "stress_ratio", run, "stress_ratios").get<double>();
    p.stress = need(stages[0], "stress_Pa", run, "the stage's stress").get<double>();
    p.duration = need(stages[0], "duration_s", run, "the stage's duration").get<double>();
    p.strength = need(strength, "ucs_Pa", run, "the strength").get<double>();
    p.failed = need(r, "failed", run, "the outcome").get<bool>();
    if (p.failed) p.time_to_failure = need(need(r, "failure", run, "a failed test has it"), "time_in_stage_s", run, "the creep life").get<double>();
    else p.time_to_failure = p.duration;
    // Immediate: the first creep step, or before 1 % of the fastest viscous time (physical-time solver).
    const bool first_step = stages[0].contains("creep_steps") && stages[0]["creep_steps"].get<double>() <= 1.0;
    const bool early = r.contains("shortest_viscous_time_s") && r["shortest_viscous_time_s"].is_number() &&
                       p.time_to_failure < 0.01 * r["shortest_viscous_time_s"].get<double>();
    p.immediate = p.failed && p.time_to_failure > 0.0 && (first_step || early);
    return p;
}

std::vector<std::filesystem::path> creep_life_runs(const std::filesystem::path& path) {
    if (!std::filesystem::is_directory(path)) throw InputError(fmt::format("{}: not a folder", path.string()));
    if (std::filesystem::exists(path / "summary.json")) return {path};
    std::vector<std::filesystem::path> runs;
    for (const auto& e : std::filesystem::directory_iterator(path))
        if (e.is_directory() && e.path().filename().string().rfind("point_", 0) == 0 && std::filesystem::exists(e.path() / "summary.json"))
            runs.push_back(e.path());
    std::sort(runs.begin(), runs.end());
    if (runs.empty()) throw InputError(fmt::format("{}: neither a run folder nor a sweep's (no point_NNNN/summary.json)", path.string()));
    return runs;
}

std::string creep_life_csv(const std::vector<CreepLifePoint>& points) {
    std::vector<CreepLifePoint> sorted = points;
    std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.stress_ratio < b.stress_ratio; });
    std::string csv = "stress_ratio,stress_Pa,time_to_failure_s,failed\n";
    for (const CreepLifePoint& p : sorted)
        csv += fmt::format("{:.17g},{:.17g},{:.17g},{}\n", p.stress_ratio, p.stress, p.time_to_failure, p.failed ? 1 : 0);
    return csv;
}

nlohmann::json creep_life_json(const std::vector<CreepLifePoint>& points, const CreepLifeFit& fit) {
    nlohmann::json runs = nlohmann::json::array();
    for (const CreepLifePoint& p : points)
        runs.push_back({{"run", p.run}, {"stress_ratio", p.stress_ratio}, {"stress_Pa", p.stress}, {"strength_Pa", p.strength},
                        {"failed", p.failed}, {"time_to_failure_s", p.time_to_failure}, {"stage_duration_s", p.duration},
                        {"immediate", p.immediate}});
    nlohmann::json law = {{"law", "t_f = A exp(-b sigma/sigma_c)"}, {"fitted", fit.ok}, {"points", fit.points}};
    if (fit.ok) {
        law["A_s"] = fit.a;
        law["b"] = fit.b;
        law["r_squared_of_ln_t"] = fit.r_squared;
    }
    return {{"fit", law}, {"runs", runs}};
}

void write_creep_life(const std::vector<CreepLifePoint>& points, const CreepLifeFit& fit, const std::filesystem::path& dir,
                      const std::string& title) {
    std::filesystem::create_directories(dir);
    write_file_atomically(dir / "creep_life.csv", creep_life_csv(points));
    write_file_atomically(dir / "creep_life.json", creep_life_json(points, fit).dump(2) + "\n");
    LinePlot plot;
    plot.title = title;
    plot.x_label = "stress ratio sigma/sigma_c [-]";
    plot.y_label = "time to failure t_f [s]";
    plot.log_y = true;
    plot.key_position = "left bottom";
    Series failed{"failed (creep life)", {}, {}, false, SeriesStyle::Points, 2.0, 1, "#d62728"};
    Series outlived{"no failure within the stage (t_f > stage)", {}, {}, false, SeriesStyle::Points, 2.0, 1, "#1f77b4"};
    Series first{"failed at once (before 1 % of the fastest viscous time; not fitted)", {}, {}, false, SeriesStyle::Points, 2.0, 1,
                 "#ff7f0e"};
    double lo = 1e300, hi = -1e300;
    for (const CreepLifePoint& p : points) {
        if (p.failed && !(p.time_to_failure > 0.0)) continue;  // failed on loading: no point on a log axis
        Series& s = p.immediate ? first : p.failed ? failed : outlived;
        s.x.push_back(p.stress_ratio);
        s.y.push_back(p.time_to_failure);
        lo = std::min(lo, p.stress_ratio);
        hi = std::max(hi, p.stress_ratio);
    }
    for (Series* s : {&failed, &first, &outlived})
        if (!s->x.empty()) plot.series.push_back(*s);
    if (fit.ok && hi > lo) {
        Series law{fmt::format("t_f = {:.3g} s exp(-{:.3g} r), R^2 = {:.3f}", fit.a, fit.b, fit.r_squared), {}, {}, false,
                   SeriesStyle::Lines, 2.0, 2, "#444444"};
        for (int k = 0; k <= 20; ++k) {
            const double r = lo + (hi - lo) * k / 20.0;
            law.x.push_back(r);
            law.y.push_back(fit.a * std::exp(-fit.b * r));
        }
        plot.series.push_back(law);
    }
    if (!plot.series.empty()) render_png(plot, dir / "creep_life.png");
}

}  // namespace creepdem
