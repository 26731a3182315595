#include "analysis/wing_cracks.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/angles.hpp"
#include "core/error.hpp"

namespace creepdem::analysis {

namespace {


double dist2(double ax, double ay, double bx, double by) { return (ax - bx) * (ax - bx) + (ay - by) * (ay - by); }

/// Whether crack c lies alongside flaw f, away from its tips (see the header, rule 2).
bool beside_flaw(const Crack& c, const FlawSpec& f, double tip_radius) {
    const double ux = std::cos(f.angle_deg * kRadiansPerDegree), uy = std::sin(f.angle_deg * kRadiansPerDegree);
    const double rx = c.x - f.centre_x, ry = c.y - f.centre_y;
    const double along = rx * ux + ry * uy, across = -rx * uy + ry * ux;
    return std::abs(across) <= tip_radius && std::abs(along) < 0.5 * f.length - tip_radius;
}

/// The largest cluster with a member within r of (x, y); clusters are ordered largest first, so the
/// first hit wins.
std::size_t tip_cluster(std::span<const Crack> cracks, std::span<const CrackCluster> clusters, double x, double y,
                        double r) {
    const double r2 = r * r;
    for (std::size_t k = 0; k < clusters.size(); ++k) {
        for (std::size_t i : clusters[k].members) {
            if (dist2(cracks[i].x, cracks[i].y, x, y) <= r2) return k;
        }
    }
    return kNoCluster;
}

}  // namespace

std::vector<FlawTip> flaw_tips(std::span<const FlawSpec> flaws) {
    std::vector<FlawTip> tips;
    for (std::size_t f = 0; f < flaws.size(); ++f) {
        const double hx = 0.5 * flaws[f].length * std::cos(flaws[f].angle_deg * kRadiansPerDegree);
        const double hy = 0.5 * flaws[f].length * std::sin(flaws[f].angle_deg * kRadiansPerDegree);
        tips.push_back({f, 0, flaws[f].centre_x - hx, flaws[f].centre_y - hy});
        tips.push_back({f, 1, flaws[f].centre_x + hx, flaws[f].centre_y + hy});
    }
    return tips;
}

WingReport find_wing_cracks(std::span<const Crack> cracks, std::span<const CrackCluster> clusters,
                            std::span<const FlawSpec> flaws, const WingOptions& options) {
    if (!(options.tip_radius > 0.0) || !std::isfinite(options.tip_radius)) {
        throw InputError(fmt::format("wing cracks: the tip radius must be a finite length > 0 m, got {}", options.tip_radius));
    }
    if (!(options.reach >= 0.0) || !std::isfinite(options.reach)) {
        throw InputError(fmt::format("wing cracks: the reach must be a finite length >= 0 m, got {}", options.reach));
    }
    const std::vector<FlawTip> tips = flaw_tips(flaws);
    const double fallback = mean_crack_length(cracks);
    WingReport report;
    for (std::size_t t = 0; t < tips.size(); ++t) {
        const FlawTip& tip = tips[t];
        const FlawSpec& flaw = flaws[tip.flaw];
        WingCrack wing;
        wing.tip = tip;
        wing.cluster = tip_cluster(cracks, clusters, tip.x, tip.y, options.tip_radius);
        if (wing.cluster != kNoCluster) {
            const double reach = options.reach > 0.0 ? options.reach : flaw.length;
            for (std::size_t i : clusters[wing.cluster].members) {
                const Crack& c = cracks[i];
                const double d2 = dist2(c.x, c.y, tip.x, tip.y);
                if (d2 > reach * reach) continue;
                bool nearest = true;
                for (std::size_t u = 0; u < tips.size() && nearest; ++u) {
                    if (u != t && dist2(c.x, c.y, tips[u].x, tips[u].y) < d2) nearest = false;
                }
                if (!nearest) continue;
                bool beside = false;
                for (const FlawSpec& f : flaws) beside = beside || beside_flaw(c, f, options.tip_radius);
                if (beside) continue;
                wing.members.push_back(i);
            }
        }
        if (wing.members.size() >= options.min_cracks) {
            wing.found = true;
            std::vector<double> x, y, w;
            for (std::size_t i : wing.members) {
                x.push_back(cracks[i].x);
                y.push_back(cracks[i].y);
                w.push_back(crack_weight(cracks[i], fallback));
                (cracks[i].type == CrackType::Shear ? wing.shear : wing.tension) += 1;
            }
            wing.axis = principal_axis_about(x, y, w, tip.x, tip.y);
            // Orient the axis away from the tip: the side holding the larger weighted projection.
            double ux = std::cos(wing.axis.angle_deg * kRadiansPerDegree), uy = std::sin(wing.axis.angle_deg * kRadiansPerDegree);
            double moment = 0.0;
            for (std::size_t k = 0; k < x.size(); ++k) moment += w[k] * ((x[k] - tip.x) * ux + (y[k] - tip.y) * uy);
            wing.direction_deg = wing.axis.angle_deg;
            if (moment < 0.0) {
                ux = -ux;
                uy = -uy;
                wing.direction_deg += 180.0;
            }
            for (std::size_t k = 0; k < x.size(); ++k) {
                wing.reach = std::max(wing.reach, (x[k] - tip.x) * ux + (y[k] - tip.y) * uy);
            }
        }
        report.wings.push_back(std::move(wing));
    }
    for (std::size_t f = 0; f < flaws.size(); ++f) {
        const WingCrack& a = report.wings[2 * f];
        const WingCrack& b = report.wings[2 * f + 1];
        FlawCoalescence c;
        c.flaw = f;
        c.coalesced = a.found && b.found;
        if (c.coalesced) {
            c.cluster = a.cluster;
            c.other_cluster = b.cluster;
            c.linked_by_cracks = a.cluster == b.cluster;
            if (c.linked_by_cracks) {
                c.angle_deg = clusters[a.cluster].axis.angle_deg;
            } else {
                std::vector<double> x, y, w;
                for (std::size_t k : {a.cluster, b.cluster}) {
                    for (std::size_t i : clusters[k].members) {
                        x.push_back(cracks[i].x);
                        y.push_back(cracks[i].y);
                        w.push_back(crack_weight(cracks[i], fallback));
                    }
                }
                c.angle_deg = principal_axis(x, y, w).angle_deg;
            }
        }
        report.coalescence.push_back(c);
    }
    return report;
}

}  // namespace creepdem::analysis
