#include "analytic/study_output.hpp"

#include <iterator>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "analytic/curve_csv.hpp"
#include "analytic/parameter_study.hpp"
#include "core/atomic_file.hpp"
#include "io/plot.hpp"

namespace creepdem::analytic {

namespace {

// Colour-blind-safe palette (Okabe & Ito), so the three curves of a table stay distinguishable.
constexpr const char* kColors[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7"};

nlohmann::json curve_summary(const StudyCurve& curve, const LoadUnloadProtocol& protocol) {
    const BbmCreepSolution s = bbm_creep_solution(curve.params, protocol.stress);
    const double t0 = protocol.load_duration;
    const double before = bbm_creep_strain(s, t0);
    const double after = bbm_recovery_strain(s, t0, t0);
    const double end = bbm_recovery_strain(s, t0, protocol.end_time);
    return nlohmann::json{
        {"label", curve.label},
        {"E1_Pa", curve.params.burgers.kelvin_modulus},
        {"eta1_Pa_s", curve.params.burgers.kelvin_viscosity},
        {"E2_Pa", curve.params.burgers.maxwell_modulus},
        {"eta2_Pa_s", curve.params.burgers.maxwell_viscosity},
        {"E3_Pa", curve.params.bond_modulus},
        {"lambda1_per_s", s.roots.slow},
        {"lambda2_per_s", s.roots.fast},
        {"tau_slow_s", -1.0 / s.roots.slow},
        {"tau_fast_s", -1.0 / s.roots.fast},
        {"C1", s.c1},
        {"C2", s.c2},
        {"strain_0plus", s.initial_strain},
        {"strain_rate_0plus_per_s", s.initial_strain_rate},
        {"strain_rate_before_unload_per_s", bbm_creep_strain_rate(s, t0)},
        {"strain_before_unload", before},
        {"strain_after_unload", after},
        {"delayed_creep_strain", before - s.initial_strain},
        {"strain_at_end", end},
        {"creep_limit", s.final_strain},
        {"recovered_fraction_at_end", 1.0 - end / before},
    };
}

}  // namespace

std::vector<std::filesystem::path> write_parameter_study(const std::filesystem::path& dir) {
    prepare_output_directory(dir);
    const LoadUnloadProtocol protocol = paper_study_protocol();
    std::vector<std::filesystem::path> written;
    nlohmann::json summary = {
        {"description", "BBM parameter study of Xia et al. (2021) Sect. 2.4, Tables 2-6 / Figure 6, recomputed "
                        "with the corrected closed forms (docs/analytic-bbm.md); convention A: E1, eta1 Kelvin; "
                        "E2, eta2 Maxwell; E3 parallel bond"},
        {"sigma0_Pa", protocol.stress},
        {"t_load_s", protocol.load_duration},
        {"t_end_s", protocol.end_time},
        {"dt_s", protocol.time_step},
        {"tables", nlohmann::json::array()},
    };
    for (const StudyTable& table : paper_parameter_study()) {
        std::vector<CsvColumn> columns;
        LinePlot plot;
        plot.title = table.title + " - BBM, σ0 = 6 MPa, unloaded at t = 0.1 s";
        plot.x_label = "time t [s]";
        plot.y_label = "strain ε [-]";
        plot.key_position = "right center";
        plot.markers.push_back(VerticalMarker{protocol.load_duration, "unloading at t = 0.1 s"});
        std::vector<double> time;
        nlohmann::json curves = nlohmann::json::array();
        for (std::size_t i = 0; i < table.curves.size(); ++i) {
            const StudyCurve& curve = table.curves[i];
            const LoadUnloadCurve c = load_unload_curve(curve.params, protocol);
            time = c.time;
            columns.push_back(CsvColumn{curve.label, c.strain});
            // The picture also gets the point eps(t_load+), so the elastic drop at unloading is drawn
            // as the vertical jump it is rather than a slope across one grid interval.
            Series s;
            s.label = fmt::format("{} = {} {}", table.symbol, short_scientific(curve.value), table.unit);
            s.color = kColors[i % std::size(kColors)];
            for (std::size_t k = 0; k < c.time.size(); ++k) {
                s.x.push_back(c.time[k]);
                s.y.push_back(c.strain[k]);
                if (c.time[k] == protocol.load_duration) {
                    s.x.push_back(protocol.load_duration);
                    s.y.push_back(bbm_recovery_strain(curve.params, protocol.stress, protocol.load_duration,
                                                      protocol.load_duration));
                }
            }
            plot.series.push_back(std::move(s));
            curves.push_back(curve_summary(curve, protocol));
        }
        const std::filesystem::path csv = dir / (table.file_stem + ".csv");
        write_file_atomically(csv, format_curves_csv(time, columns));
        written.push_back(csv);
        const std::filesystem::path png = dir / (table.file_stem + ".png");
        render_png(plot, png);
        written.push_back(png);
        summary["tables"].push_back(
            {{"file_stem", table.file_stem}, {"title", table.title}, {"parameter", table.parameter}, {"curves", curves}});
    }
    const std::filesystem::path json = dir / "study.json";
    write_file_atomically(json, summary.dump(2) + "\n");
    written.push_back(json);
    return written;
}

}  // namespace creepdem::analytic
