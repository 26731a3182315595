#pragma once
// Minimal 2D vector for geometry code outside the hot loops (the hot loops work on SoA arrays).

#include <cmath>

namespace creepdem {

struct Vec2 {
    double x = 0.0;
    double y = 0.0;
};

constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
constexpr Vec2 operator*(Vec2 a, double s) { return {s * a.x, s * a.y}; }
constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
constexpr double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
// sqrt, not std::hypot: DEM magnitudes are nowhere near overflow, and glibc's hypot is ~10x slower.
inline double length(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }

}  // namespace creepdem
