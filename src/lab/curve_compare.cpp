#include "lab/curve_compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/csv_reader.hpp"
#include "io/text_file.hpp"

namespace creepdem::lab {

SimCurve parse_sim_history(std::string_view text, std::string_view source) {
    static const std::vector<std::string> required = {"physical_time", "axial_strain"};
    const CsvTable table = parse_csv(text, source, required);
    const auto t = table.column("physical_time");
    const auto e = table.column("axial_strain");
    SimCurve sim;
    sim.source = std::string(source);
    sim.has_stages = table.has_column("stage");
    std::span<const double> stage;
    if (sim.has_stages) stage = table.column("stage");
    bool stage1_found = false;
    for (std::size_t r = 0; r < table.num_rows(); ++r) {
        if (!std::isfinite(t[r]) || !std::isfinite(e[r])) {
            throw InputError(fmt::format("{}:{}: physical_time and axial_strain must be finite numbers", source,
                                         table.line_numbers[r]));
        }
        if (sim.has_stages && !stage1_found && stage[r] >= 1.0) {
            stage1_found = true;
            sim.stage1_start = r > 0 ? t[r - 1] : t[r];
        }
        if (!sim.time.empty() && t[r] == sim.time.back()) {
            sim.strain.back() = e[r];  // the later sample of one instant
            continue;
        }
        if (!sim.time.empty() && t[r] < sim.time.back()) {
            throw InputError(fmt::format("{}:{}: column 'physical_time': {} is before the previous row's {}; expected "
                                         "non-decreasing times",
                                         source, table.line_numbers[r], t[r], sim.time.back()));
        }
        sim.time.push_back(t[r]);
        sim.strain.push_back(e[r]);
    }
    if (sim.has_stages && !stage1_found) {
        throw InputError(fmt::format("{}: no row with stage >= 1; expected the history of a creep run", source));
    }
    if (sim.has_stages && table.has_column("axial_stress")) {
        // When each stage reached its load (see the header): the first row within 1 % of the median.
        const auto stress = table.column("axial_stress");
        std::vector<std::vector<std::size_t>> rows_of;
        for (std::size_t r = 0; r < table.num_rows(); ++r) {
            if (!(stage[r] >= 1.0) || !std::isfinite(stress[r])) continue;
            const auto k = static_cast<std::size_t>(stage[r]);
            if (rows_of.size() < k) rows_of.resize(k);
            rows_of[k - 1].push_back(r);
        }
        sim.stage_loaded_time.assign(rows_of.size(), std::numeric_limits<double>::quiet_NaN());
        for (std::size_t k = 0; k < rows_of.size(); ++k) {
            if (rows_of[k].empty()) continue;
            std::vector<double> s;
            for (std::size_t r : rows_of[k]) s.push_back(stress[r]);
            std::nth_element(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(s.size() / 2), s.end());
            const double held = s[s.size() / 2];
            for (std::size_t r : rows_of[k])
                if (std::abs(stress[r] - held) <= 0.01 * std::abs(held)) {
                    sim.stage_loaded_time[k] = t[r];
                    break;
                }
        }
    }
    if (sim.time.size() < 2) throw InputError(fmt::format("{}: need at least two distinct times", source));
    return sim;
}

SimCurve read_sim_history(const std::filesystem::path& path) {
    return parse_sim_history(read_text_file(path), path.string());
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xi) {
    auto hi = std::upper_bound(x.begin(), x.end(), xi);
    if (hi == x.end()) return y.back();  // xi == x.back()
    if (hi == x.begin()) return y.front();
    const auto i = static_cast<std::size_t>(hi - x.begin());
    const double w = (xi - x[i - 1]) / (x[i] - x[i - 1]);
    return y[i - 1] + w * (y[i] - y[i - 1]);
}

CompareResult compare_curves(const SimCurve& sim, const StagedCurve& lab, Alignment alignment) {
    CompareResult res;
    if (alignment == Alignment::FirstStage) res.time_shift = lab.stages.front().start_time - sim.stage1_start;
    const LabCurve& c = lab.curve;
    res.sim_at_lab.assign(c.size(), std::numeric_limits<double>::quiet_NaN());
    const double t_first = sim.time.front() + res.time_shift, t_last = sim.time.back() + res.time_shift;
    std::vector<double> all_lab, all_sim;
    for (const LabStage& st : lab.stages) {
        std::vector<double> lab_e, sim_e;
        std::size_t first_compared = 0;
        const auto k = static_cast<std::size_t>(st.number);
        const double loaded = k >= 1 && k <= sim.stage_loaded_time.size() ? sim.stage_loaded_time[k - 1]
                                                                           : std::numeric_limits<double>::quiet_NaN();
        for (std::size_t r = st.first_row; r <= st.last_row; ++r) {
            if (c.time[r] < t_first || c.time[r] > t_last) {
                ++res.rows_outside;
                continue;
            }
            if (std::isfinite(loaded) && c.time[r] - res.time_shift < loaded) {
                ++res.rows_in_load_steps;
                continue;
            }
            const double e = interpolate(sim.time, sim.strain, c.time[r] - res.time_shift);
            res.sim_at_lab[r] = e;
            if (lab_e.empty()) first_compared = r;
            res.rows.push_back(r);
            lab_e.push_back(c.strain[r]);
            sim_e.push_back(e);
        }
        if (lab_e.empty()) continue;
        StageErrors se;
        se.stage = st.number;
        se.stress = st.stress;
        se.fitted = true;
        se.stats = error_stats(lab_e, sim_e);
        // Index of the worst row as a row of the lab curve (compared rows of a stage are contiguous).
        se.stats.max_relative_index += first_compared;
        res.stages.push_back(se);
        all_lab.insert(all_lab.end(), lab_e.begin(), lab_e.end());
        all_sim.insert(all_sim.end(), sim_e.begin(), sim_e.end());
    }
    if (res.rows.empty()) {
        throw InputError(fmt::format("{}: no stage row of {} lies in the simulated time span {:.4g} h to {:.4g} h "
                                     "(time shift {:.4g} h); check the files and the alignment",
                                     sim.source, c.source, t_first / 3600.0, t_last / 3600.0, res.time_shift / 3600.0));
    }
    res.overall = error_stats(all_lab, all_sim);
    res.overall.max_relative_index = res.rows[res.overall.max_relative_index];
    return res;
}

}  // namespace creepdem::lab
