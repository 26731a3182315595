#pragma once
// Degrees to radians, one constant for every file that converts the same way.

#include <numbers>

namespace creepdem {

inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

}  // namespace creepdem
