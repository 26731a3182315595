#include "protocols/strain_time_plot.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "io/plot.hpp"

namespace creepdem {

void write_strain_time_png(const HistoryTable& history, const std::vector<StageMarker>& stages,
                           const std::string& title, const std::filesystem::path& file) {
    LinePlot plot;
    plot.title = title;
    plot.x_label = "physical time [h]";
    plot.y_label = "axial strain [%]";
    plot.y2_label = "cracks [-]";
    plot.key_position = "left center";  // the stage labels sit along the top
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

}  // namespace creepdem
