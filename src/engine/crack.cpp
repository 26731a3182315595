#include "engine/crack.hpp"

#include <cmath>
#include <iterator>
#include <numbers>

#include <fmt/format.h>

namespace creepdem {

std::string_view to_string(CrackType type) {
    switch (type) {
        case CrackType::Tension: return "tension";
        case CrackType::Shear: return "shear";
    }
    return "unknown";
}

double crack_angle_deg(double nx, double ny) {
    // Normal angle in (-180, 180], plus 90 deg for the contact plane, folded into [0, 180).
    double a = std::atan2(ny, nx) * (180.0 / std::numbers::pi) + 90.0;
    a = std::fmod(a, 180.0);
    if (a < 0.0) a += 180.0;
    if (a >= 180.0) a -= 180.0;
    return a;
}

std::string cracks_csv(std::span<const Crack> cracks) {
    std::string out = "step,time,x,y,angle_deg,type,id1,id2,stress,strength,normal_stress,length,model\n";
    auto it = std::back_inserter(out);
    for (const Crack& c : cracks) {
        // {} gives the shortest representation that round-trips (fmt, like std::to_chars).
        fmt::format_to(it, "{},{},{},{},{},{},{},{},{},{},{},{},{}\n", c.step, c.time, c.x, c.y, c.angle_deg,
                       to_string(c.type), c.id1, c.id2, c.stress, c.strength, c.normal_stress, c.length, c.model);
    }
    return out;
}

}  // namespace creepdem
