#include "engine/models/parallel_bond.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "core/random.hpp"
#include "io/table_reader.hpp"

namespace creepdem {

namespace {

// splitmix64 finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mix.
std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

// Normal deviate truncated to > 0, by rejection (= the normal law conditioned on > 0). A mean of a few
// standard deviations accepts almost every draw; 1000 rejections in a row (probability < 0.5^1000
// for mean > 0) would mean a broken generator, and then the mean is used.
double positive_normal(Rng& rng, double mean, double sd) {
    if (!(sd > 0.0) || !std::isfinite(mean)) return mean;
    for (int tries = 0; tries < 1000; ++tries) {
        const double v = rng.normal(mean, sd);
        if (v > 0.0) return v;
    }
    return mean;
}

}  // namespace

ParallelBondModel::State ParallelBondModel::create(const Params& p, const ContactGeometry& g) {
    State s;
    s.linear = LinearModel::create(p.linear, g);
    // A wall has R1 = infinity: the ball alone sets the bond size and length, as in linear.cpp.
    const double r = g.with_wall ? g.radius2 : std::min(g.radius1, g.radius2);
    const double length = g.with_wall ? g.radius2 : g.radius1 + g.radius2;
    s.radius = p.radius_multiplier * r;
    s.area = 2.0 * s.radius * g.thickness;                                  // A = 2 R_bar t
    s.inertia = (2.0 / 3.0) * s.radius * s.radius * s.radius * g.thickness;  // I = 2/3 R_bar^3 t
    double kn_bar = 0.0, ks_bar = 0.0;
    if (p.bond_normal_stiffness > 0.0) {
        kn_bar = p.bond_normal_stiffness;
        ks_bar = p.bond_shear_stiffness;
    } else {
        kn_bar = p.bond_effective_modulus / length;  // P&C 2004: E_bar_c = kn_bar (R_A + R_B)
        ks_bar = kn_bar / p.bond_stiffness_ratio;
    }
    s.kn_area = kn_bar * s.area;
    s.ks_area = ks_bar * s.area;
    s.kn_inertia = kn_bar * s.inertia;
    s.tensile_strength = p.tensile_strength;
    s.cohesion = p.cohesion;
    s.tan_friction = std::tan(p.friction_angle_deg * std::numbers::pi / 180.0);
    s.moment_contribution = p.moment_contribution;
    s.shear_law = p.shear_strength_law;
    return s;
}

ParallelBondModel::Strengths ParallelBondModel::draw_strengths(const Params& p, std::uint32_t id1, std::uint32_t id2) {
    const std::uint64_t lo = std::min(id1, id2), hi = std::max(id1, id2);
    Rng rng(splitmix64(p.strength_seed ^ splitmix64((lo << 32) | hi)));
    Strengths out;
    out.tensile = positive_normal(rng, p.tensile_strength, p.tensile_strength_sd);
    out.cohesion = positive_normal(rng, p.cohesion, p.cohesion_sd);
    return out;
}

ParallelBondModel::State ParallelBondModel::create_bonded(const Params& p, const ContactGeometry& g,
                                                          std::uint32_t id1, std::uint32_t id2) {
    State s = create(p, g);
    const Strengths st = draw_strengths(p, id1, id2);
    s.tensile_strength = st.tensile;
    s.cohesion = st.cohesion;
    s.bonded = true;
    return s;
}

double ParallelBondModel::bond_strain_energy(const State& s) {
    if (!s.bonded) return 0.0;
    double e = 0.0;
    if (s.kn_area > 0.0) e += s.bond_fn * s.bond_fn / (2.0 * s.kn_area);
    if (s.ks_area > 0.0) e += s.bond_fs * s.bond_fs / (2.0 * s.ks_area);
    if (s.kn_inertia > 0.0) e += s.bond_moment * s.bond_moment / (2.0 * s.kn_inertia);
    return e;
}

double ParallelBondModel::strain_energy(const State& s, double overlap) {
    return LinearModel::strain_energy(s.linear, overlap) + bond_strain_energy(s);
}

ParallelBondModel::Params ParallelBondModel::read(TableReader& t) {
    Params p;
    p.linear = LinearModel::read(t);
    p.bond_normal_stiffness = t.number_or("bond_normal_stiffness", 0.0, Range::positive());
    p.bond_shear_stiffness = t.number_or("bond_shear_stiffness", 0.0, Range::positive());
    p.bond_effective_modulus = t.number_or("bond_effective_modulus", 0.0, Range::positive());
    p.bond_stiffness_ratio = t.number_or("bond_stiffness_ratio", 1.0, Range::positive());
    p.radius_multiplier = t.number_or("radius_multiplier", 1.0, Range::positive());
    p.moment_contribution = t.number_or("moment_contribution", 1.0, Range::closed(0.0, 1.0));
    p.tensile_strength = t.number("tensile_strength", Range::positive());
    p.tensile_strength_sd = t.number_or("tensile_strength_sd", 0.0, Range::non_negative());
    p.cohesion = t.number("cohesion", Range::positive());
    p.cohesion_sd = t.number_or("cohesion_sd", 0.0, Range::non_negative());
    p.friction_angle_deg = t.number_or("friction_angle_deg", 0.0, {0.0, 90.0, false, true});
    p.shear_strength_law = read_shear_strength_law(t);
    p.strength_seed = static_cast<std::uint64_t>(
        t.integer_or("strength_seed", 0, 0, std::numeric_limits<std::int64_t>::max()));
    if (const std::string problem = validate(p); !problem.empty()) t.fail("model", problem);
    return p;
}

std::string validate(const ParallelBondModel::Params& p) {
    if (std::string linear = validate(p.linear); !linear.empty()) return "linear part: " + linear;
    auto finite_nonneg = [](double v) { return std::isfinite(v) && v >= 0.0; };
    if (!finite_nonneg(p.bond_normal_stiffness) || !finite_nonneg(p.bond_shear_stiffness) ||
        !finite_nonneg(p.bond_effective_modulus)) {
        return "bond stiffness and modulus must be finite and non-negative";
    }
    if (p.bond_normal_stiffness > 0.0) {
        if (p.bond_effective_modulus > 0.0) {
            return "give either bond_normal_stiffness/bond_shear_stiffness or bond_effective_modulus, not both";
        }
        if (!(p.bond_shear_stiffness > 0.0)) return "bond_shear_stiffness (Pa/m) must be > 0 when bond_normal_stiffness is given";
    } else if (!(p.bond_effective_modulus > 0.0)) {
        return "either bond_normal_stiffness (Pa/m) or bond_effective_modulus (Pa) must be given and > 0";
    }
    if (!(std::isfinite(p.bond_stiffness_ratio) && p.bond_stiffness_ratio > 0.0)) return "bond_stiffness_ratio must be > 0";
    if (!(std::isfinite(p.radius_multiplier) && p.radius_multiplier > 0.0)) {
        return fmt::format("radius_multiplier must be > 0, got {}", p.radius_multiplier);
    }
    if (!(p.moment_contribution >= 0.0 && p.moment_contribution <= 1.0)) {
        return fmt::format("moment_contribution must be in [0, 1], got {}", p.moment_contribution);
    }
    // +infinity is allowed for the strengths (an unbreakable bond, programmatic use).
    if (!(p.tensile_strength > 0.0)) return fmt::format("tensile_strength (Pa) must be > 0, got {}", p.tensile_strength);
    if (!(p.cohesion > 0.0)) return fmt::format("cohesion (Pa) must be > 0, got {}", p.cohesion);
    if (!finite_nonneg(p.tensile_strength_sd)) return "tensile_strength_sd (Pa) must be finite and >= 0";
    if (!finite_nonneg(p.cohesion_sd)) return "cohesion_sd (Pa) must be finite and >= 0";
    if (!(p.friction_angle_deg >= 0.0 && p.friction_angle_deg < 90.0)) {
        return fmt::format("friction_angle_deg must be in [0, 90) degrees, got {}", p.friction_angle_deg);
    }
    return {};
}

}  // namespace creepdem
