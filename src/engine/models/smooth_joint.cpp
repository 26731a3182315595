#include "engine/models/smooth_joint.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "io/table_reader.hpp"

namespace creepdem {

namespace {
constexpr double kDegree = std::numbers::pi / 180.0;
}

SmoothJointModel::State SmoothJointModel::create(const Params& p, const ContactGeometry& g) {
    State s;
    // A wall has R1 = infinity: the ball alone sets the joint size (a joint is meant for ball-ball pairs).
    const double r = g.with_wall ? g.radius2 : std::min(g.radius1, g.radius2);
    const double length = g.with_wall ? g.radius2 : g.radius1 + g.radius2;
    s.radius = p.radius_multiplier * r;
    s.area = 2.0 * s.radius * g.thickness;  // A = 2 R_bar t (PFC smoothjoint, 2D)
    double kn_bar = p.normal_stiffness, ks_bar = p.shear_stiffness;
    if (!(kn_bar > 0.0)) {
        kn_bar = p.effective_modulus / length;  // as the parallel bond: E* = kn_bar (R1 + R2)
        ks_bar = kn_bar / p.stiffness_ratio;
    }
    s.kn_area = kn_bar * s.area;
    s.ks_area = ks_bar * s.area;
    s.mu = p.friction;
    s.tan_dilation = std::tan(p.dilation_angle_deg * kDegree);
    s.tensile_strength = p.tensile_strength;
    s.cohesion = p.cohesion;
    s.tan_friction = std::tan(p.friction_angle_deg * kDegree);
    s.shear_law = p.shear_strength_law;
    // Joint plane at angle a from +x: normal (-sin a, cos a); turned towards body 2 at the first update.
    s.jx = -std::sin(p.joint_angle_deg * kDegree);
    s.jy = std::cos(p.joint_angle_deg * kDegree);
    s.centre_gap = g.gap;
    return s;
}

SmoothJointModel::State SmoothJointModel::create_bonded(const Params& p, const ContactGeometry& g, std::uint32_t,
                                                        std::uint32_t) {
    State s = create(p, g);
    s.bonded = p.tensile_strength > 0.0 && p.cohesion > 0.0;
    return s;
}

void SmoothJointModel::force_break(State& s) {
    if (!s.bonded) return;
    s.failure.record(nearer_failure_mode(tensile_stress(s), s.tensile_strength, shear_stress(s), shear_strength(s)),
                     tensile_stress(s), s.pending_crack);
    const double before = strain_energy(s, 0.0);
    s.bonded = false;
    if (s.overlap <= 0.0) {  // as update(): an open unbonded joint carries nothing
        s.joint_fn = s.joint_fs = 0.0;
    } else {
        const double limit = s.mu * s.joint_fn;
        if (std::abs(s.joint_fs) > limit) s.joint_fs = s.joint_fs > 0.0 ? limit : -limit;
    }
    s.failure.fracture_energy += before - strain_energy(s, 0.0);
}

double SmoothJointModel::strain_energy(const State& s, double) {
    double e = 0.0;
    if (s.kn_area > 0.0) e += s.joint_fn * s.joint_fn / (2.0 * s.kn_area);
    if (s.ks_area > 0.0) e += s.joint_fs * s.joint_fs / (2.0 * s.ks_area);
    return e;
}

SmoothJointModel::Params SmoothJointModel::read(TableReader& t) {
    Params p;
    p.normal_stiffness = t.number_or("normal_stiffness", 0.0, Range::positive());
    p.shear_stiffness = t.number_or("shear_stiffness", 0.0, Range::positive());
    p.effective_modulus = t.number_or("effective_modulus", 0.0, Range::positive());
    p.stiffness_ratio = t.number_or("stiffness_ratio", 1.0, Range::positive());
    p.radius_multiplier = t.number_or("radius_multiplier", 1.0, Range::positive());
    p.friction = t.number("friction", Range::non_negative());
    p.dilation_angle_deg = t.number_or("dilation_angle_deg", 0.0, {0.0, 90.0, false, true});
    p.tensile_strength = t.number_or("tensile_strength", 0.0, Range::non_negative());
    p.cohesion = t.number_or("cohesion", 0.0, Range::non_negative());
    p.friction_angle_deg = t.number_or("friction_angle_deg", 0.0, {0.0, 90.0, false, true});
    p.shear_strength_law = read_shear_strength_law(t);
    p.joint_angle_deg = t.number_or("joint_angle_deg", 0.0, Range::closed(-360.0, 360.0));
    if (const std::string problem = validate(p); !problem.empty()) t.fail("model", problem);
    return p;
}

std::string validate(const SmoothJointModel::Params& p) {
    auto finite_nonneg = [](double v) { return std::isfinite(v) && v >= 0.0; };
    if (!finite_nonneg(p.normal_stiffness) || !finite_nonneg(p.shear_stiffness) || !finite_nonneg(p.effective_modulus)) {
        return "joint stiffness and modulus must be finite and non-negative";
    }
    if (p.normal_stiffness > 0.0) {
        if (p.effective_modulus > 0.0) return "give either normal_stiffness/shear_stiffness or effective_modulus, not both";
        if (!(p.shear_stiffness > 0.0)) return "shear_stiffness (Pa/m) must be > 0 when normal_stiffness is given";
    } else if (!(p.effective_modulus > 0.0)) {
        return "either normal_stiffness (Pa/m, with shear_stiffness) or effective_modulus (Pa) must be given and > 0";
    } else if (p.shear_stiffness > 0.0) {
        return "shear_stiffness goes with normal_stiffness; with effective_modulus give stiffness_ratio";
    }
    if (!(std::isfinite(p.stiffness_ratio) && p.stiffness_ratio > 0.0)) return "stiffness_ratio must be > 0";
    if (!(std::isfinite(p.radius_multiplier) && p.radius_multiplier > 0.0)) {
        return fmt::format("radius_multiplier must be > 0, got {}", p.radius_multiplier);
    }
    if (!finite_nonneg(p.friction)) return "friction must be finite and >= 0";
    if (!(p.dilation_angle_deg >= 0.0 && p.dilation_angle_deg < 90.0)) {
        return fmt::format("dilation_angle_deg must be in [0, 90) degrees, got {}", p.dilation_angle_deg);
    }
    if (!(p.friction_angle_deg >= 0.0 && p.friction_angle_deg < 90.0)) {
        return fmt::format("friction_angle_deg must be in [0, 90) degrees, got {}", p.friction_angle_deg);
    }
    // +infinity is allowed for the strengths (an unbreakable joint, programmatic use).
    if (!(p.tensile_strength >= 0.0) || !(p.cohesion >= 0.0)) return "tensile_strength and cohesion (Pa) must be >= 0";
    if ((p.tensile_strength > 0.0) != (p.cohesion > 0.0)) {
        return "a bonded joint needs both tensile_strength and cohesion > 0; an unbonded joint neither";
    }
    if (!std::isfinite(p.joint_angle_deg)) return "joint_angle_deg must be finite";
    return {};
}

}  // namespace creepdem
