#include "specimen/genesis.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "io/seconds_clock.hpp"
#include "specimen/dense_packing.hpp"

namespace creepdem {

namespace {


constexpr const char* kGenesisInterrupted =
    "during the specimen's genesis; no specimen was saved: run the same command again to make it from the start";
constexpr std::uint64_t kCheckInterval = 50;        // cycles between two checks of the force ratio
constexpr std::uint64_t kMaxEquilibriumCycles = 4000;
constexpr int kMaxIsotropicIterations = 30;
constexpr double kMaxRadiusStep = 0.01;             // largest relative radius change per iteration
constexpr int kFloaterRounds = 12;                  // enlarge rounds; what is left then is removed
constexpr int kFrictionlessIterations = 6;          // frictionless isotropic steps before friction is on
constexpr std::uint64_t kFrictionlessCycles = 1500; // cycles after each of them (they never reach 1e-3)
constexpr int kOuterRounds = 8;                     // isotropic stress <-> floaters alternations
constexpr std::size_t kCageObstacles = 10;          // nearest obstacles tried for the cage circle


void check_definition(const GenesisDef& d) {
    auto fail = [](const std::string& what) { throw InputError("[specimen.genesis]: " + what); };
    if (!(d.width > 0.0 && d.height > 0.0)) fail("width and height must be > 0");
    if (!(d.radius_min > 0.0 && d.radius_max >= d.radius_min)) fail("need 0 < radius_min <= radius_max");
    if (!(d.isotropic_stress > 0.0)) fail("isotropic_stress must be > 0");
    if (!(d.isotropic_tolerance > 0.0 && d.isotropic_tolerance < 1.0)) fail("isotropic_tolerance must be in (0, 1)");
    if (d.min_contacts < 0 || d.min_contacts > 6) fail("min_contacts must be in [0, 6]");
    if (!(d.floater_max_growth >= 0.0)) fail("floater_max_growth must be >= 0");
}

// Cycles until the unbalanced-force ratio is below `tolerance` (checked every kCheckInterval cycles)
// or kMaxEquilibriumCycles have run. Returns the last ratio.
double cycle_to_equilibrium(World& world, double tolerance, std::uint64_t& cycles,
                            std::uint64_t max_cycles = kMaxEquilibriumCycles) {
    double ratio = std::numeric_limits<double>::infinity();
    for (std::uint64_t done = 0; done < max_cycles; done += kCheckInterval) {
        // Ctrl-C: a half-made specimen is worth nothing, so stop at once and save none (docs/checkpoints.md).
        if (interrupt_requested()) throw Interrupted{0, kGenesisInterrupted};
        poll_host_interrupt();  // Python: KeyboardInterrupt
        world.run(kCheckInterval);
        cycles += kCheckInterval;
        ratio = world.unbalanced_force_ratio();
        if (ratio < tolerance) break;
    }
    return ratio;
}

// d(mean stress)/d(ln radius scale) if every contact followed the scaling affinely: an overlap grows
// by (R1 + R2) dm (R1 at a wall), its force by kn times that, with kn = fn/overlap (linear model).
// The real assembly is softer (contacts open, grains rearrange), so steps from it undershoot.
double affine_stiffness(const World& world, double area) {
    const ParticleStore& p = world.particles();
    double k = 0.0;
    world.for_each_contact([&](const ContactView& c) {
        if (!(c.overlap > 0.0) || !(c.fn > 0.0)) return;
        const double reach = c.with_wall ? p.radius[c.i] : p.radius[c.i] + p.radius[c.j];
        k += (c.fn / c.overlap) * reach * (reach - c.overlap);
    });
    return k / (2.0 * area * world.settings().thickness);
}

void scale_radii(World& world, double factor) {
    ParticleStore& p = world.particles();
    for (std::uint32_t i = 0; i < p.size(); ++i) world.set_radius(i, p.radius[i] * factor);
}

// Mean stress of each wall, compression > 0 [Pa]: bottom, right, top, left (the order of
// make_dense_assembly).
std::array<double, 4> wall_stresses(const World& world) {
    std::array<double, 4> s{};
    const auto walls = world.walls();
    CREEPDEM_ASSERT(walls.size() == 4);
    const double t = world.settings().thickness;
    for (std::size_t k = 0; k < 4; ++k) {
        const Vec2 d = walls[k].p1 - walls[k].p0;
        const double len = length(d);
        const Vec2 inward{-d.y / len, d.x / len};  // walls run counter-clockwise round the box
        s[k] = -dot(walls[k].force, inward) / (len * t);
    }
    return s;
}

// ---- step 2: isotropic stress ----------------------------------------------------------------------

struct IsotropicResult {
    double stress = 0.0;
    int iterations = 0;
};

// Scales all radii by a common factor, with cycling, until the mean stress is within tolerance.
// Newton-like steps on x = ln(scale), from the affine stiffness or the secant of the last two
// equilibria (the affine estimate is an upper bound on the real stiffness), safeguarded by bisection
// once the target is bracketed: near jamming the stress jumps from 0 to MPa within 1% of radius.
// With `best_effort` (the frictionless pass, whose equilibria are slow and noisy) it gives up quietly
// after kFrictionlessIterations; otherwise it throws after kMaxIsotropicIterations.
IsotropicResult install_isotropic_stress(World& world, const GenesisDef& d, double area, double& scale,
                                         bool best_effort, std::uint64_t& cycles) {
    IsotropicResult r;
    std::optional<std::pair<double, double>> previous;  // (ln scale, stress)
    double log_scale = std::log(scale);
    double below = -std::numeric_limits<double>::infinity(), above = std::numeric_limits<double>::infinity();
    for (;; ++r.iterations) {
        r.stress = assembly_mean_stress(world, area);
        if (std::abs(r.stress - d.isotropic_stress) <= d.isotropic_tolerance * d.isotropic_stress) return r;
        if (best_effort && r.iterations == kFrictionlessIterations) return r;
        if (r.iterations == kMaxIsotropicIterations) {
            throw SimulationError(fmt::format(
                "genesis: the isotropic stress did not converge to {:g} Pa (+-{:g}%) in {} radius changes "
                "(last {:g} Pa); raise [specimen.genesis] isotropic_tolerance or isotropic_stress",
                d.isotropic_stress, 100 * d.isotropic_tolerance, kMaxIsotropicIterations, r.stress));
        }
        (r.stress < d.isotropic_stress ? below : above) = log_scale;
        double slope = affine_stiffness(world, area);
        if (previous && log_scale != previous->first) {
            const double secant = (r.stress - previous->second) / (log_scale - previous->first);
            if (secant > 0.0) slope = std::min(slope, secant);
        }
        // No force-carrying contacts at all: grow by the largest step.
        double step = slope > 0.0 ? (d.isotropic_stress - r.stress) / slope : kMaxRadiusStep;
        step = std::clamp(step, -kMaxRadiusStep, kMaxRadiusStep);
        const double next = log_scale + step;
        if (std::isfinite(below) && std::isfinite(above) && !(next > std::min(below, above) && next < std::max(below, above))) {
            step = 0.5 * (below + above) - log_scale;  // bisection
        }
        previous = {log_scale, r.stress};
        const double factor = std::exp(step);
        scale_radii(world, factor);
        log_scale += step;
        scale *= factor;
        cycle_to_equilibrium(world, d.ratio_tolerance, cycles, best_effort ? kFrictionlessCycles : kMaxEquilibriumCycles);
    }
}

// ---- step 3: floaters ------------------------------------------------------------------------------

// A disk (centre c, radius r) or a wall line {q : n.q = offset}, n pointing into the box.
struct Obstacle {
    bool line = false;
    Vec2 c;
    double r = 0.0;
    Vec2 n;
    double offset = 0.0;

    double gap(Vec2 q, double rad) const { return line ? dot(n, q) - offset - rad : length(q - c) - r - rad; }
    Vec2 direction_from(Vec2 q) const {  // unit vector from q towards the touching point
        if (line) return -1.0 * n;
        const Vec2 d = c - q;
        return (1.0 / length(d)) * d;
    }
};

struct Circle {
    Vec2 c;
    double r;
};

// Circles tangent to three obstacles from outside (Apollonius' problem): at most two.
// Obstacles are in coordinates local to the floater, so that the arithmetic is well conditioned.
int tangent_circles(const Obstacle* o[3], Circle out[2]) {
    const Obstacle* ref = nullptr;
    for (int k = 0; k < 3; ++k)
        if (!o[k]->line) { ref = o[k]; break; }
    // Rows a.q + b r = e: a line gives n.q - r = offset; a disk k, less the reference disk 0, gives
    // 2 (c_k - c_0).q + 2 (r_k - r_0) r = |c_k|^2 - |c_0|^2 - r_k^2 + r_0^2.
    struct Row { Vec2 a; double b, e; };
    Row rows[3];
    int nrows = 0;
    for (int k = 0; k < 3; ++k) {
        if (o[k] == ref) continue;
        if (o[k]->line) {
            rows[nrows++] = {o[k]->n, -1.0, o[k]->offset};
        } else {
            rows[nrows++] = {2.0 * (o[k]->c - ref->c), 2.0 * (o[k]->r - ref->r),
                             dot(o[k]->c, o[k]->c) - dot(ref->c, ref->c) - o[k]->r * o[k]->r + ref->r * ref->r};
        }
    }
    if (!ref) {  // three lines: a 3x3 linear system (Cramer)
        const Row& A = rows[0]; const Row& B = rows[1]; const Row& C = rows[2];
        auto det3 = [](double a1, double a2, double a3, double b1, double b2, double b3, double c1, double c2, double c3) {
            return a1 * (b2 * c3 - b3 * c2) - a2 * (b1 * c3 - b3 * c1) + a3 * (b1 * c2 - b2 * c1);
        };
        const double D = det3(A.a.x, A.a.y, A.b, B.a.x, B.a.y, B.b, C.a.x, C.a.y, C.b);
        if (std::abs(D) < 1e-12) return 0;
        const double x = det3(A.e, A.a.y, A.b, B.e, B.a.y, B.b, C.e, C.a.y, C.b) / D;
        const double y = det3(A.a.x, A.e, A.b, B.a.x, B.e, B.b, C.a.x, C.e, C.b) / D;
        const double r = det3(A.a.x, A.a.y, A.e, B.a.x, B.a.y, B.e, C.a.x, C.a.y, C.e) / D;
        if (!(r > 0.0)) return 0;
        out[0] = {{x, y}, r};
        return 1;
    }
    // q = u + v r from the two rows, then |q - c_0| = r + r_0 is a quadratic in r.
    const Row& A = rows[0]; const Row& B = rows[1];
    const double det = cross(A.a, B.a);
    const double scale = length(A.a) * length(B.a);
    if (!(std::abs(det) > 1e-10 * scale)) return 0;
    const Vec2 u{(A.e * B.a.y - B.e * A.a.y) / det, (A.a.x * B.e - B.a.x * A.e) / det};
    const Vec2 v{-(A.b * B.a.y - B.b * A.a.y) / det, -(A.a.x * B.b - B.a.x * A.b) / det};
    const Vec2 w = u - ref->c;
    const double qa = dot(v, v) - 1.0, qb = 2.0 * (dot(w, v) - ref->r), qc = dot(w, w) - ref->r * ref->r;
    double roots[2];
    int nroots = 0;
    if (std::abs(qa) < 1e-12) {
        if (qb != 0.0) roots[nroots++] = -qc / qb;
    } else {
        const double disc = qb * qb - 4.0 * qa * qc;
        if (disc < 0.0) return 0;
        const double s = std::sqrt(disc);
        const double q = -0.5 * (qb + (qb >= 0.0 ? s : -s));  // stable form of the two roots
        roots[nroots++] = q / qa;
        if (q != 0.0) roots[nroots++] = qc / q;
    }
    int n = 0;
    for (int k = 0; k < nroots; ++k)
        if (roots[k] > 0.0) out[n++] = {u + roots[k] * v, roots[k]};
    return n;
}

// Cell grid over the particles for the cage searches of one floater round.
class NeighbourGrid {
public:
    NeighbourGrid(const ParticleStore& p, double width, double height, double cell)
        : cell_(cell),
          nx_(std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(width / cell)))),
          ny_(std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(height / cell)))),
          start_(static_cast<std::size_t>(nx_ * ny_) + 1, 0) {
        std::vector<std::size_t> cell_of(p.size());
        for (std::size_t i = 0; i < p.size(); ++i) {
            cell_of[i] = index(p.x[i], p.y[i]);
            ++start_[cell_of[i] + 1];
        }
        for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
        entries_.resize(p.size());
        std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
        for (std::size_t i = 0; i < p.size(); ++i) entries_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
    }
    // Particles in the cells within `reach` of (x, y), in a fixed order.
    template <class F>
    void for_each_near(double x, double y, double reach, F&& f) const {
        const auto ring = static_cast<std::int64_t>(std::ceil(reach / cell_));
        const auto cx = clamp_x(x), cy = clamp_y(y);
        for (std::int64_t yy = std::max<std::int64_t>(0, cy - ring); yy <= std::min(ny_ - 1, cy + ring); ++yy)
            for (std::int64_t xx = std::max<std::int64_t>(0, cx - ring); xx <= std::min(nx_ - 1, cx + ring); ++xx) {
                const auto c = static_cast<std::size_t>(yy * nx_ + xx);
                for (std::size_t k = start_[c]; k < start_[c + 1]; ++k) f(entries_[k]);
            }
    }

private:
    std::int64_t clamp_x(double x) const { return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(x / cell_)), 0, nx_ - 1); }
    std::int64_t clamp_y(double y) const { return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(y / cell_)), 0, ny_ - 1); }
    std::size_t index(double x, double y) const { return static_cast<std::size_t>(clamp_y(y) * nx_ + clamp_x(x)); }
    double cell_;
    std::int64_t nx_, ny_;
    std::vector<std::size_t> start_;
    std::vector<std::uint32_t> entries_;
};

// The largest empty circle of floater i's cage, with every other grain and the walls held fixed: the
// circle tangent to three obstacles whose touching directions surround its centre (so the three
// contacts hold it in equilibrium), overlapping nothing, with its centre inside the floater's disk.
std::optional<Circle> cage_circle(const ParticleStore& p, std::uint32_t i, const NeighbourGrid& grid,
                                  double reach, double width, double height) {
    const Vec2 origin{p.x[i], p.y[i]};
    const double ri = p.radius[i];
    std::vector<Obstacle> obs;
    // Walls in local coordinates: bottom y >= 0, top y <= height, left x >= 0, right x <= width.
    obs.push_back({true, {}, 0.0, {0.0, 1.0}, -origin.y});
    obs.push_back({true, {}, 0.0, {0.0, -1.0}, origin.y - height});
    obs.push_back({true, {}, 0.0, {1.0, 0.0}, -origin.x});
    obs.push_back({true, {}, 0.0, {-1.0, 0.0}, origin.x - width});
    grid.for_each_near(origin.x, origin.y, reach, [&](std::uint32_t k) {
        if (k == i) return;
        const Vec2 c{p.x[k] - origin.x, p.y[k] - origin.y};
        if (length(c) - p.radius[k] < reach) obs.push_back({false, c, p.radius[k], {}, 0.0});
    });
    // Candidate tangency sets: the obstacles nearest to the floater's surface.
    std::vector<std::size_t> order(obs.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    auto gap0 = [&](std::size_t k) { return obs[k].gap({0.0, 0.0}, ri); };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return gap0(a) < gap0(b); });
    const std::size_t m = std::min(order.size(), kCageObstacles);
    std::optional<Circle> best;
    for (std::size_t a = 0; a < m; ++a)
        for (std::size_t b = a + 1; b < m; ++b)
            for (std::size_t c = b + 1; c < m; ++c) {
                const Obstacle* tri[3] = {&obs[order[a]], &obs[order[b]], &obs[order[c]]};
                Circle sol[2];
                const int ns = tangent_circles(tri, sol);
                for (int s = 0; s < ns; ++s) {
                    const Circle& cc = sol[s];
                    if (length(cc.c) > ri || (best && cc.r <= best->r)) continue;
                    // The three touching directions must surround the centre.
                    const Vec2 d0 = tri[0]->direction_from(cc.c), d1 = tri[1]->direction_from(cc.c),
                               d2 = tri[2]->direction_from(cc.c);
                    const double s0 = cross(d0, d1), s1 = cross(d1, d2), s2 = cross(d2, d0);
                    if (!((s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0))) continue;
                    bool empty = true;
                    for (const Obstacle& o : obs)
                        if (o.gap(cc.c, cc.r) < -1e-9 * cc.r) { empty = false; break; }
                    if (empty) best = Circle{origin + cc.c, cc.r};
                }
            }
    return best;
}

double max_radius(const ParticleStore& p) {
    double r = 0.0;
    for (double x : p.radius) r = std::max(r, x);
    return r;
}

std::vector<std::uint32_t> find_floaters(const World& world, int min_contacts) {
    const auto counts = contact_counts(world);
    std::vector<std::uint32_t> f;
    for (std::uint32_t i = 0; i < counts.size(); ++i)
        if (static_cast<int>(counts[i]) < min_contacts) f.push_back(i);
    return f;
}

// Mean overlap / radius over the force-carrying grain-grain contacts: the overlap a floater is given
// at each of its new contacts, so that it carries about the mean contact force (the isotropic stress).
double mean_overlap_ratio(const World& world) {
    const ParticleStore& p = world.particles();
    double sum = 0.0;
    std::size_t n = 0;
    world.for_each_contact([&](const ContactView& c) {
        if (c.with_wall || !(c.overlap > 0.0)) return;
        sum += c.overlap / std::min(p.radius[c.i], p.radius[c.j]);
        ++n;
    });
    return n ? sum / static_cast<double>(n) : 0.0;
}

struct FloaterResult {
    std::size_t found = 0;     // floaters at the first count
    std::size_t enlarged = 0;  // grains moved and enlarged (a grain may be counted in several rounds)
    std::size_t removed = 0;
    double max_growth = 0.0;   // largest relative radius increase of an enlarged grain
};

void remove_grains(World& world, const std::vector<std::uint32_t>& which) {
    std::vector<bool> mask(world.particles().size(), false);
    for (std::uint32_t i : which) mask[i] = true;
    world.remove_particles(mask);
}

void eliminate_floaters(World& world, const GenesisDef& d, FloaterResult& r, std::uint64_t& cycles) {
    if (d.min_contacts == 0) return;
    for (int round = 0;; ++round) {
        const auto floaters = find_floaters(world, d.min_contacts);
        if (round == 0) r.found = floaters.size();
        if (floaters.empty()) return;
        std::vector<std::uint32_t> doomed;
        if (round >= kFloaterRounds) {
            doomed = floaters;  // what enlarging could not fix in kFloaterRounds rounds
        } else {
            ParticleStore& p = world.particles();
            const double overlap = mean_overlap_ratio(world);
            const double rmax = max_radius(p) * (1.0 + d.floater_max_growth);
            const double reach = 4.0 * rmax;  // a cage circle (centre within R_i, radius <= rmax) lies within it
            const NeighbourGrid grid(p, d.width, d.height, 2.0 * rmax);
            for (std::uint32_t i : floaters) {
                const auto circle = cage_circle(p, i, grid, reach, d.width, d.height);
                const double grown = circle ? circle->r * (1.0 + overlap) : 0.0;
                if (!circle || grown > p.radius[i] * (1.0 + d.floater_max_growth)) {
                    doomed.push_back(i);
                    continue;
                }
                r.max_growth = std::max(r.max_growth, grown / p.radius[i] - 1.0);
                p.x[i] = circle->c.x;
                p.y[i] = circle->c.y;
                p.vx[i] = p.vy[i] = p.omega[i] = 0.0;
                world.set_radius(i, grown);
                ++r.enlarged;
            }
            world.invalidate_contacts();
        }
        r.removed += doomed.size();
        if (!doomed.empty()) remove_grains(world, doomed);
        // No removal cascade: removing grains lowers the stress and opens contacts, so after a removal
        // the caller installs the isotropic stress again before looking for floaters once more.
        if (round >= kFloaterRounds) {
            cycle_to_equilibrium(world, d.ratio_tolerance, cycles);
            return;
        }
        cycle_to_equilibrium(world, d.ratio_tolerance, cycles);
    }
}

// Friction of every contact, existing and future (no shear force exists when it is switched on, so
// switching leaves the state unchanged).
void set_friction(World& world, const GenesisDef& d, double mu) {
    LinearModel::Params lp;
    lp.effective_modulus = d.effective_modulus;
    lp.stiffness_ratio = d.stiffness_ratio;
    lp.friction = mu;
    world.set_default_models(lp, lp);
    for (auto& st : world.ball_table<LinearModel>().state) st.mu = mu;
    for (auto& st : world.wall_table<LinearModel>().state) st.mu = mu;
}

}  // namespace

double assembly_mean_stress(const World& world, double area) {
    const ParticleStore& p = world.particles();
    double sum = 0.0;
    world.for_each_contact([&](const ContactView& c) {
        const double branch = (c.with_wall ? p.radius[c.i] : p.radius[c.i] + p.radius[c.j]) - c.overlap;
        sum += c.fn * branch;
    });
    return sum / (2.0 * area * world.settings().thickness);
}

Specimen make_specimen(const GenesisDef& def, int threads) {
    check_definition(def);
    const double t0 = steady_seconds();
    // Count from the box area: N = A (1 - n) / (pi E[R^2]), E[R^2] = (a^2 + ab + b^2)/3 for R ~ U[a, b].
    const double a = def.radius_min, b = def.radius_max;
    const double mean_r2 = (a * a + a * b + b * b) / 3.0;
    const double area = def.width * def.height;
    const auto count = static_cast<std::size_t>(std::llround(area * (1.0 - def.porosity) / (std::numbers::pi * mean_r2)));
    if (count > (std::size_t{1} << 30))
        throw KeyedInputError("specimen.genesis.radius_min",
                              fmt::format("the box holds {} grains at these radii, more than 2^30; raise the radii or "
                                          "shrink the box (width, height)", count));
    if (count < 10)
        throw KeyedInputError("specimen.genesis.width",
                              fmt::format("the box holds only {} grains at this porosity and these radii; enlarge it "
                                          "(width, height) or lower radius_min/radius_max", count));

    // 1. Compaction at the target porosity in a walled box of the right aspect ratio.
    DensePackingOptions o;
    o.count = count;
    o.rmin = a;
    o.rmax = b;
    o.density = def.density;
    o.thickness = def.thickness;
    o.aspect_ratio = def.width / def.height;
    o.target_porosity = def.porosity;
    o.seed = def.seed;
    o.threads = threads;
    o.effective_modulus = def.effective_modulus;
    o.stiffness_ratio = def.stiffness_ratio;
    o.friction = 0.0;  // frictionless to the end: as dense as the target porosity allows (see the doc)
    o.ratio_tolerance = def.ratio_tolerance;
    DensePackingReport dense;
    World world = make_dense_assembly(o, &dense);
    std::uint64_t cycles = dense.cycles;
    const double compaction_stress = assembly_mean_stress(world, dense.width * dense.height);

    // Fit to the exact box: positions and radii scaled by W / w. The linear model's kn = E* t min(R)/R̄
    // does not change with size, so forces scale with the overlaps and every stress is unchanged.
    const double fit = def.width / dense.width;
    {
        ParticleStore& p = world.particles();
        for (std::uint32_t i = 0; i < p.size(); ++i) {
            p.x[i] *= fit;
            p.y[i] *= fit;
            world.set_radius(i, p.radius[i] * fit);
        }
        const double w = def.width, h = def.height;
        const std::array<std::pair<Vec2, Vec2>, 4> box = {{{{0, 0}, {w, 0}}, {{w, 0}, {w, h}}, {{w, h}, {0, h}}, {{0, h}, {0, 0}}}};
        auto walls = world.walls();
        CREEPDEM_ASSERT(walls.size() == 4);
        for (std::size_t k = 0; k < 4; ++k) {
            walls[k].p0 = box[k].first;
            walls[k].p1 = box[k].second;
        }
        world.invalidate_contacts();
    }
    double radius_scale = fit;  // final radius / drawn radius, the same for every grain not enlarged

    // 2 and 3, alternated until both hold: enlarged floaters add a little stress and removed ones take
    // some away, which the next isotropic step corrects (and it may make new floaters, which the next
    // round fixes).
    // The first isotropic pass is frictionless, like the compaction: shrinking frictional grains from
    // the compaction stress opens so many contacts that ~40% of the grains become floaters (measured),
    // while a frictionless assembly keeps Z ~ 4. Frictionless equilibria near jamming are slow and
    // noisy, so that pass only gets close (kFrictionlessIterations steps); then friction comes on (no
    // shear force exists, so the state does not change), and the frictional corrections and floater
    // rounds converge fast.
    IsotropicResult iso;
    FloaterResult floaters;
    int outer = 0;
    for (;; ++outer) {
        if (outer == 0) {
            set_friction(world, def, 0.0);
            iso.iterations += install_isotropic_stress(world, def, area, radius_scale, true, cycles).iterations;
            set_friction(world, def, def.friction);
            cycle_to_equilibrium(world, def.ratio_tolerance, cycles);
        }
        iso.iterations += install_isotropic_stress(world, def, area, radius_scale, false, cycles).iterations;
        FloaterResult fr;
        eliminate_floaters(world, def, fr, cycles);
        if (outer == 0) floaters.found = fr.found;
        floaters.enlarged += fr.enlarged;
        floaters.removed += fr.removed;
        floaters.max_growth = std::max(floaters.max_growth, fr.max_growth);
        iso.stress = assembly_mean_stress(world, area);
        const bool stress_ok = std::abs(iso.stress - def.isotropic_stress) <= def.isotropic_tolerance * def.isotropic_stress;
        const bool no_floaters = def.min_contacts == 0 || find_floaters(world, def.min_contacts).empty();
        if ((stress_ok && no_floaters) || outer + 1 == kOuterRounds) break;
    }
    const double ratio = world.unbalanced_force_ratio();

    // The specimen starts at rest.
    ParticleStore& p = world.particles();
    std::fill(p.vx.begin(), p.vx.end(), 0.0);
    std::fill(p.vy.begin(), p.vy.end(), 0.0);
    std::fill(p.omega.begin(), p.omega.end(), 0.0);

    // Report.
    const auto counts = contact_counts(world);
    std::size_t total = 0, left = 0;
    for (std::uint32_t c : counts) {
        total += c;
        if (static_cast<int>(c) < def.min_contacts) ++left;
    }
    std::size_t contacts = 0, wall_contacts = 0;
    double max_overlap = 0.0, max_contact_stress = 0.0, sum_contact_stress = 0.0;
    world.for_each_contact([&](const ContactView& c) {
        const double rmin = c.with_wall ? p.radius[c.i] : std::min(p.radius[c.i], p.radius[c.j]);
        ++(c.with_wall ? wall_contacts : contacts);
        max_overlap = std::max(max_overlap, c.overlap / rmin);
        // Normal force over the cross-section 2 R_min t that a parallel bond of radius multiplier 1 has.
        const double s = c.fn / (2.0 * rmin * def.thickness);
        max_contact_stress = std::max(max_contact_stress, s);
        sum_contact_stress += s;
    });
    const auto ws = wall_stresses(world);
    Specimen s = specimen_from_world(world, 0.0, 0.0, def.width, def.height);
    double solid = 0.0;
    for (double r : p.radius) solid += std::numbers::pi * r * r;
    s.genesis = {{"key", genesis_key(def)},
                 {"particles", s.size()},
                 {"box_m", {0.0, 0.0, def.width, def.height}},
                 {"porosity", 1.0 - solid / area},
                 {"target_porosity", def.porosity},
                 {"compaction_porosity", dense.porosity},
                 {"compaction_stress_Pa", compaction_stress},
                 {"contacts", contacts},
                 {"wall_contacts", wall_contacts},
                 {"mean_coordination", p.size() ? static_cast<double>(total) / static_cast<double>(p.size()) : 0.0},
                 {"isotropic_stress_Pa", iso.stress},
                 {"isotropic_stress_target_Pa", def.isotropic_stress},
                 {"wall_stress_Pa", {{"bottom", ws[0]}, {"right", ws[1]}, {"top", ws[2]}, {"left", ws[3]}}},
                 {"isotropic_iterations", iso.iterations},
                 {"radius_scale", radius_scale},
                 {"min_contacts", def.min_contacts},
                 {"floaters_found", floaters.found},
                 {"floaters_enlarged", floaters.enlarged},
                 {"floaters_removed", floaters.removed},
                 {"floaters_left", left},
                 {"floater_max_growth", floaters.max_growth},
                 {"genesis_rounds", outer + 1},
                 {"max_overlap_ratio", max_overlap},
                 {"mean_contact_stress_Pa", contacts + wall_contacts ? sum_contact_stress / static_cast<double>(contacts + wall_contacts) : 0.0},
                 {"max_contact_stress_Pa", max_contact_stress},
                 {"unbalanced_ratio", ratio},
                 {"cycles", cycles},
                 {"compaction_cycles", dense.cycles},
                 {"compaction_seconds", dense.seconds},
                 {"seconds", steady_seconds() - t0}};
    return s;
}

std::string genesis_key(const GenesisDef& d) {
    return fmt::format("genesis 2: w={:.17g} h={:.17g} rmin={:.17g} rmax={:.17g} rho={:.17g} n={:.17g} t={:.17g} "
                       "E={:.17g} kr={:.17g} mu={:.17g} tol={:.17g} s0={:.17g} s0tol={:.17g} nf={} "
                       "growth={:.17g} seed={}",
                       d.width, d.height, d.radius_min, d.radius_max, d.density, d.porosity, d.thickness,
                       d.effective_modulus, d.stiffness_ratio, d.friction, d.ratio_tolerance, d.isotropic_stress,
                       d.isotropic_tolerance, d.min_contacts, d.floater_max_growth, d.seed);
}

}  // namespace creepdem
