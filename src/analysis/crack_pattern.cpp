#include "analysis/crack_pattern.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "core/angles.hpp"
#include "core/atomic_file.hpp"
#include "io/json_summary.hpp"
#include "render/rose_diagram.hpp"

namespace creepdem::analysis {

namespace {


nlohmann::json rank_or_null(std::size_t cluster) {
    return cluster == kNoCluster ? nlohmann::json(nullptr) : nlohmann::json(cluster + 1);
}

nlohmann::json cluster_json(const CrackCluster& c, std::size_t rank) {
    return {{"rank", rank},
            {"cracks", c.size()},
            {"tension", c.tension},
            {"shear", c.shear},
            {"length_m", json_number(c.length)},
            {"angle_deg", json_number(c.axis.angle_deg)},
            {"angle_from_horizontal_deg", json_number(angle_from_horizontal_deg(c.axis.angle_deg))},
            {"linearity", json_number(c.axis.linearity())},
            {"centroid_m", {json_number(c.centroid_x), json_number(c.centroid_y)}}};
}

}  // namespace

CrackPatternOptions default_crack_pattern_options(double max_grain_radius) {
    CrackPatternOptions o;
    // Two largest grain diameters: the crack log holds broken bonds only, and with about two bonds per
    // grain a fracture also runs through unbonded contacts, so consecutive cracks along it can be two
    // grains apart (docs/crack-pattern.md, "Link distance").
    o.link_distance = 4.0 * max_grain_radius;
    o.wings.tip_radius = o.link_distance;
    o.wings.reach = 0.0;
    return o;
}

std::vector<CrackStageCounts> crack_counts_by_stage(std::span<const double> strain, std::span<const double> stress,
                                                    std::span<const double> tension, std::span<const double> shear) {
    if (stress.size() != strain.size() || tension.size() != strain.size() || shear.size() != strain.size()) {
        throw std::invalid_argument("crack_counts_by_stage: columns of different lengths");
    }
    std::vector<CrackStageCounts> stages;
    if (strain.empty()) return stages;
    auto at = [&](const char* name, std::size_t k) {
        stages.push_back({name, strain[k], stress[k], static_cast<std::size_t>(tension[k]), static_cast<std::size_t>(shear[k])});
    };
    const auto peak = static_cast<std::size_t>(std::max_element(stress.begin(), stress.end()) - stress.begin());
    const double threshold = std::max(1.0, 0.01 * (tension[peak] + shear[peak]));
    for (std::size_t k = 0; k <= peak; ++k) {
        if (tension[k] + shear[k] >= threshold) {
            at("crack_initiation", k);
            break;
        }
    }
    at("peak", peak);
    at("final", strain.size() - 1);
    return stages;
}

CrackPattern analyse_crack_pattern(std::span<const Crack> cracks, std::span<const FlawSpec> flaws,
                                   const CrackPatternOptions& options) {
    CrackPattern p;
    p.clusters = find_crack_clusters(cracks, options.link_distance);
    p.wings = find_wing_cracks(cracks, p.clusters, flaws, options.wings);
    return p;
}

AxialMean axial_mean(std::span<const double> angles_deg, std::span<const double> weights) {
    if (!weights.empty() && weights.size() != angles_deg.size()) {
        throw std::invalid_argument("axial_mean: angles and weights of different lengths");
    }
    double c = 0.0, s = 0.0, sw = 0.0;
    for (std::size_t i = 0; i < angles_deg.size(); ++i) {
        const double w = weights.empty() ? 1.0 : weights[i];
        c += w * std::cos(2.0 * angles_deg[i] * kRadiansPerDegree);
        s += w * std::sin(2.0 * angles_deg[i] * kRadiansPerDegree);
        sw += w;
    }
    if (!(sw > 0.0)) return {};
    return {fold_axial_deg(0.5 * std::atan2(s, c) / kRadiansPerDegree), std::hypot(c, s) / sw};
}

std::string clusters_csv(std::span<const CrackCluster> clusters) {
    std::string out =
        "rank,cracks,tension,shear,centroid_x,centroid_y,length,angle_deg,angle_from_horizontal_deg,linearity,"
        "crack_length_sum\n";
    auto it = std::back_inserter(out);
    for (std::size_t k = 0; k < clusters.size(); ++k) {
        const CrackCluster& c = clusters[k];
        fmt::format_to(it, "{},{},{},{},{},{},{},{},{},{},{}\n", k + 1, c.size(), c.tension, c.shear, c.centroid_x,
                       c.centroid_y, c.length, c.axis.angle_deg, angle_from_horizontal_deg(c.axis.angle_deg),
                       c.axis.linearity(), c.crack_length_sum);
    }
    return out;
}

nlohmann::json crack_pattern_json(const CrackPattern& p, std::span<const Crack> cracks, std::span<const FlawSpec> flaws,
                                  const CrackPatternOptions& options, std::span<const CrackStageCounts> stages) {
    nlohmann::json j;
    j["definitions"] = "docs/crack-pattern.md";
    j["link_distance_m"] = json_number(options.link_distance);
    j["tip_radius_m"] = json_number(options.wings.tip_radius);
    std::size_t tension = 0, shear = 0;
    std::vector<double> angles, weights;
    const double fallback = mean_crack_length(cracks);
    for (const Crack& c : cracks) {
        (c.type == CrackType::Shear ? shear : tension) += 1;
        angles.push_back(c.angle_deg);
        weights.push_back(crack_weight(c, fallback));
    }
    j["cracks"] = {{"tension", tension}, {"shear", shear}, {"total", cracks.size()}};
    nlohmann::json st = nlohmann::json::array();
    for (const CrackStageCounts& s : stages) {
        st.push_back({{"stage", s.stage},
                      {"axial_strain", json_number(s.axial_strain)},
                      {"axial_stress_Pa", json_number(s.axial_stress)},
                      {"tension", s.tension},
                      {"shear", s.shear}});
    }
    j["counts_by_stage"] = st;
    const AxialMean mean = axial_mean(angles, weights);
    j["orientation"] = {{"mean_angle_deg", cracks.empty() ? nlohmann::json(nullptr) : json_number(mean.angle_deg)},
                        {"mean_angle_from_horizontal_deg",
                         cracks.empty() ? nlohmann::json(nullptr) : json_number(angle_from_horizontal_deg(mean.angle_deg))},
                        {"resultant_length", json_number(mean.resultant)}};
    nlohmann::json main = nlohmann::json::array();
    for (std::size_t k = 0; k < p.clusters.size() && main.size() < options.main_clusters; ++k) {
        if (p.clusters[k].size() < options.min_main_cracks) break;  // sorted by size
        main.push_back(cluster_json(p.clusters[k], k + 1));
    }
    j["clusters"] = {{"count", p.clusters.size()},
                     {"largest_fraction_of_cracks",
                      cracks.empty() ? 0.0 : static_cast<double>(p.clusters[0].size()) / static_cast<double>(cracks.size())},
                     {"main", main}};
    nlohmann::json wings = nlohmann::json::array();
    for (const WingCrack& w : p.wings.wings) {
        nlohmann::json e = {{"flaw", w.tip.flaw},
                            {"tip", w.tip.end},
                            {"tip_m", {json_number(w.tip.x), json_number(w.tip.y)}},
                            {"found", w.found},
                            {"cluster", rank_or_null(w.cluster)},
                            {"cracks", w.members.size()},
                            {"reach_limit_m", json_number(options.wings.reach > 0.0 ? options.wings.reach
                                                                                   : flaws[w.tip.flaw].length)}};
        if (w.found) {
            e["tension"] = w.tension;
            e["shear"] = w.shear;
            e["angle_deg"] = json_number(w.axis.angle_deg);
            e["angle_from_horizontal_deg"] = json_number(angle_from_horizontal_deg(w.axis.angle_deg));
            e["direction_deg"] = json_number(w.direction_deg);
            e["reach_m"] = json_number(w.reach);
            e["linearity"] = json_number(w.axis.linearity());
        }
        wings.push_back(e);
    }
    j["wing_cracks"] = wings;
    nlohmann::json co = nlohmann::json::array();
    for (const FlawCoalescence& c : p.wings.coalescence) {
        nlohmann::json e = {{"flaw", c.flaw},
                            {"flaw_angle_deg", json_number(flaws[c.flaw].angle_deg)},
                            {"coalesced", c.coalesced},
                            {"linked_by", c.coalesced ? nlohmann::json(c.linked_by_cracks ? "cracks" : "flaw")
                                                      : nlohmann::json(nullptr)},
                            {"clusters", {rank_or_null(c.cluster), rank_or_null(c.other_cluster)}}};
        e["angle_deg"] = c.coalesced ? json_number(c.angle_deg) : nlohmann::json(nullptr);
        e["angle_from_horizontal_deg"] = c.coalesced ? json_number(angle_from_horizontal_deg(c.angle_deg)) : nlohmann::json(nullptr);
        co.push_back(e);
    }
    j["coalescence"] = co;
    return j;
}

nlohmann::json write_crack_pattern(const std::filesystem::path& dir, std::span<const Crack> cracks,
                                   std::span<const FlawSpec> flaws, const CrackPatternOptions& options,
                                   std::span<const CrackStageCounts> stages, const std::string& title) {
    const CrackPattern p = analyse_crack_pattern(cracks, flaws, options);
    write_file_atomically(dir / "clusters.csv", clusters_csv(p.clusters));
    std::vector<double> angles;
    std::vector<PictureCrackType> types;
    for (const Crack& c : cracks) {
        angles.push_back(c.angle_deg);
        types.push_back(c.type == CrackType::Shear ? PictureCrackType::Shear : PictureCrackType::Tension);
    }
    RoseOptions rose;
    rose.bin_deg = options.rose_bin_deg;
    render_rose_png(angles, types, dir / "crack_rose.png", title, rose);
    nlohmann::json j = crack_pattern_json(p, cracks, flaws, options, stages);
    j["clusters"]["csv"] = "clusters.csv";
    j["orientation"]["rose"] = "crack_rose.png";
    return j;
}

}  // namespace creepdem::analysis
