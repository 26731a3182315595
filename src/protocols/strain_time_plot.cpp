#include "protocols/strain_time_plot.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "io/plot.hpp"
#include "protocols/creep_stages.hpp"

namespace creepdem {

void write_strain_time_png(const HistoryTable& history, const std::vector<StageMarker>& stages,
                           const std::string& title, const std::filesystem::path& file) {
    LinePlot plot;
    plot.title = title;
    plot.x_label = "physical time [h]";
    plot.y_label = "axial strain [%]";
    plot.y2_label = "cracks [-]";
    plot.key_position = "tmargin center horizontal";  // above the plot: no stage step or crack count is covered
    Series strain, cracks;
    strain.label = "axial strain";
    strain.color = "black";
    cracks.label = "cracks (tension + shear)";
    cracks.color = "#d62728";
    cracks.on_y2 = true;
    cracks.dash_type = 2;
    const auto tp = history.column("physical_time");
    const auto e = history.column("axial_strain");
    const auto cr = history.column("cracks");
    for (std::size_t r = 1; r < history.num_rows(); ++r) {
        strain.x.push_back(tp[r] / 3600.0);
        strain.y.push_back(100 * e[r]);
        cracks.x.push_back(tp[r] / 3600.0);
        cracks.y.push_back(cr[r]);
    }
    // A run that ends in a collapse (the last sample many times the strain before it) would squash
    // the whole test into the bottom of the plot: the axes then stop above the samples before it,
    // and the title says where the last one went.
    if (strain.y.size() > 2) {
        double before = 0.0, cracks_before = 0.0;
        for (std::size_t k = 0; k + 1 < strain.y.size(); ++k) {
            before = std::max(before, strain.y[k]);
            cracks_before = std::max(cracks_before, cracks.y[k]);
        }
        if (before > 0.0 && strain.y.back() > 3.0 * before) {
            plot.y_max = 1.25 * before;
            plot.y2_max = std::max(1.0, 1.25 * cracks_before);
            plot.title += fmt::format(" [end off scale: {:.3g} %, {:g} cracks]", strain.y.back(), cracks.y.back());
        }
    }
    plot.series = {strain, cracks};
    for (const auto& st : stages) plot.markers.push_back({st.start_time / 3600.0, fmt::format("{:g} MPa", st.stress / 1e6), 0.96});
    render_png(plot, file);
}

void write_creep_view_pngs(const HistoryTable& history, const std::vector<StageCreep>& stages, std::size_t window,
                           const std::string& title, const std::filesystem::path& strain_png,
                           const std::filesystem::path& rate_png) {
    // A qualitative palette (Tableau 10) in stage order; more stages repeat it with another dash.
    static constexpr const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                               "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
    LinePlot strain_plot, rate_plot;
    strain_plot.title = title + ": creep per stage";
    strain_plot.x_label = "time since the load step settled [h]";
    strain_plot.y_label = "creep strain / the stage's instantaneous strain [%]";
    strain_plot.key_position = "outside right top";  // a legend beside the plot never covers a curve
    rate_plot.title = title + ": creep rate per stage";
    rate_plot.x_label = strain_plot.x_label;
    rate_plot.y_label = "creep strain rate [1/s]";
    rate_plot.key_position = "outside right top";
    rate_plot.log_y = true;
    const auto t = history.column("physical_time");
    const auto e = history.column("axial_strain");
    std::vector<double> peaks;  // each stage's largest creep ratio, for the axis below
    for (std::size_t k = 0; k < stages.size(); ++k) {
        const StageCreep& st = stages[k];
        if (st.last_row <= st.settled_row || st.last_row >= history.num_rows()) continue;
        Series strain, rate;
        strain.label = rate.label = fmt::format("{:g} MPa", st.stress / 1e6);
        strain.color = rate.color = kColours[k % std::size(kColours)];
        strain.dash_type = rate.dash_type = 1 + static_cast<int>(k / std::size(kColours));
        const std::size_t n = st.last_row - st.settled_row + 1;
        const auto ts = t.subspan(st.settled_row, n), es = e.subspan(st.settled_row, n);
        const std::vector<double> r = windowed_rate(ts, es, window);
        // The stage's instantaneous strain: from the sample before its load change (its first row).
        const double instantaneous = es[0] - e[st.first_row];
        if (!(std::abs(instantaneous) > 0.0)) continue;
        double peak = 0.0;
        for (std::size_t j = 0; j < n; ++j) {
            const double hours = (ts[j] - ts[0]) / 3600.0;
            strain.x.push_back(hours);
            strain.y.push_back(100 * (es[j] - es[0]) / instantaneous);
            peak = std::max(peak, strain.y.back());
            if (r[j] > 0.0 && std::isfinite(r[j])) {
                rate.x.push_back(hours);
                rate.y.push_back(r[j]);
            }
        }
        peaks.push_back(peak);
        strain_plot.series.push_back(std::move(strain));
        if (!rate.x.empty()) rate_plot.series.push_back(std::move(rate));
    }
    // A failing last stage (creep many times the others') would flatten every other curve: the axis then
    // stops above the others and the title says so, as in strain_time.png.
    if (peaks.size() > 1) {
        const double others = *std::max_element(peaks.begin(), peaks.end() - 1);
        if (others > 0.0 && peaks.back() > 3.0 * others) {
            strain_plot.y_max = 1.25 * others;
            strain_plot.title += fmt::format(" [last stage off scale: {:.3g} %]", peaks.back());
        }
    }
    if (!strain_plot.series.empty()) render_png(strain_plot, strain_png);
    if (!rate_plot.series.empty()) render_png(rate_plot, rate_png);
}

}  // namespace creepdem
