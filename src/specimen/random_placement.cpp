#include "specimen/random_placement.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/random.hpp"

namespace creepdem {

void place_random_disks(World& world, const RandomParticlesDef& def, std::uint64_t seed) {
    Rng rng(seed);
    const double cell = 2.0 * def.radius_max;
    const double w = def.x_max - def.x_min, h = def.y_max - def.y_min;
    const auto nx = static_cast<std::int64_t>(std::ceil(w / cell)) + 1;
    const auto ny = static_cast<std::int64_t>(std::ceil(h / cell)) + 1;
    std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(nx * ny));
    auto& p = world.particles();
    auto cell_of = [&](double x, double y) {
        const auto cx = std::clamp<std::int64_t>(static_cast<std::int64_t>((x - def.x_min) / cell), 0, nx - 1);
        const auto cy = std::clamp<std::int64_t>(static_cast<std::int64_t>((y - def.y_min) / cell), 0, ny - 1);
        return std::pair{cx, cy};
    };
    // Disks already in the world (inside the region) block placement too.
    for (std::uint32_t i = 0; i < p.size(); ++i) {
        const auto [cx, cy] = cell_of(p.x[i], p.y[i]);
        cells[static_cast<std::size_t>(cy * nx + cx)].push_back(i);
    }
    const std::uint64_t max_attempts = 200 * def.count + 1000;
    std::uint64_t placed = 0, attempts = 0;
    double area = 0.0;
    while (placed < def.count && attempts < max_attempts) {
        ++attempts;
        const double r = rng.uniform(def.radius_min, def.radius_max);
        if (w < 2.0 * r || h < 2.0 * r) continue;
        const double x = rng.uniform(def.x_min + r, def.x_max - r);
        const double y = rng.uniform(def.y_min + r, def.y_max - r);
        const auto [cx, cy] = cell_of(x, y);
        bool free = true;
        for (std::int64_t dy = -1; dy <= 1 && free; ++dy) {
            for (std::int64_t dx = -1; dx <= 1 && free; ++dx) {
                const std::int64_t xx = cx + dx, yy = cy + dy;
                if (xx < 0 || yy < 0 || xx >= nx || yy >= ny) continue;
                for (std::uint32_t j : cells[static_cast<std::size_t>(yy * nx + xx)]) {
                    const double ddx = p.x[j] - x, ddy = p.y[j] - y, reach = p.radius[j] + r;
                    if (ddx * ddx + ddy * ddy < reach * reach) {
                        free = false;
                        break;
                    }
                }
            }
        }
        if (!free) continue;
        const std::uint32_t i = world.add_particle(x, y, r, def.density);
        p.vx[i] = def.velocity.x;
        p.vy[i] = def.velocity.y;
        cells[static_cast<std::size_t>(cy * nx + cx)].push_back(i);
        area += std::numbers::pi * r * r;
        ++placed;
    }
    if (placed < def.count) {
        throw KeyedInputError("particles.count", fmt::format(
            "could place only {} of {} disks in the region ({:.3g} m x {:.3g} m, packing fraction "
            "reached {:.2f}); random placement jams near 0.55: enlarge the region or lower count",
            placed, def.count, w, h, area / (w * h)));
    }
}

}  // namespace creepdem
