// FIRE relaxation (engine/fire.hpp): on a small bonded specimen under a platen load it reaches the
// same equilibrium as long damped explicit cycling with a servo platen (the independent path), in far
// fewer cycles, and it gives the same bits with 1 and 2 threads.
//
// The specimen is a hexagonal lattice of bonded disks with slightly scattered radii between a fixed
// bottom wall and a top platen, every contact frictionless (the shear force of a frictional contact
// remembers the path by which its grains came together), so the bonds alone carry shear: the bonded
// assembly is then elastic and its equilibrium under a platen force is unique up to a horizontal
// translation, whatever path reaches it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"

#include "engine/fire.hpp"
#include "engine/world.hpp"
#include "engine/servo.hpp"
#include "table7_bond.hpp"

namespace creepdem {
namespace {

constexpr double kR = 0.4e-3;

struct Specimen {
    World world;
    std::uint32_t bottom = 0, top = 0;
    double width = 0.0;
};

// columns x rows disks of radius R (1 - 3 % scatter) on a hexagonal lattice of pitch 2R, all bonded.
void build(Specimen& s, int columns, int rows, unsigned seed) {
    World& w = s.world;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> shrink(0.0, 0.03);
    const double dy = std::sqrt(3.0) * kR;
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < columns; ++c) {
            const double x = kR + 2.0 * kR * c + (r % 2 ? kR : 0.0);
            w.add_particle(x, kR + dy * r, kR * (1.0 - shrink(rng)), 2600.0);
        }
    }
    s.width = 2.0 * kR * columns + kR;
    const double top_y = kR + dy * (rows - 1) + kR;
    s.bottom = w.add_wall({"bottom", {-kR, 0.0}, {s.width + kR, 0.0}, {}, {}, {}, 0.0});
    s.top = w.add_wall({"top", {s.width + kR, top_y}, {-kR, top_y}, {}, {}, {}, 0.0});
    ParallelBondModel::Params bond = test::table7_bond();
    bond.linear.friction = 0.0;  // path-independent: the linear part carries no shear
    bond.tensile_strength = bond.cohesion = std::numeric_limits<double>::infinity();
    LinearModel::Params wall = bond.linear;
    wall.friction = 0.0;
    w.set_default_models(bond.linear, wall);
    w.timestep();
    ASSERT_GT(w.install_bonds(bond, 0.1 * kR), static_cast<std::size_t>(2 * columns * rows));
}

double platen_y(const Specimen& s) { return s.world.walls()[s.top].p0.y; }

// The largest difference of a grain's position between two solves of the same lattice: vertical, and
// horizontal after the mean horizontal shift (the equilibrium is unique up to a horizontal translation).
double worst_grain_difference(const Specimen& a, const Specimen& b) {
    const auto& pa = a.world.particles();
    const auto& pb = b.world.particles();
    double worst = 0.0, shift = 0.0;
    for (std::size_t i = 0; i < pa.size(); ++i) shift += (pa.x[i] - pb.x[i]) / static_cast<double>(pa.size());
    for (std::size_t i = 0; i < pa.size(); ++i)
        worst = std::max({worst, std::abs(pa.x[i] - pb.x[i] - shift), std::abs(pa.y[i] - pb.y[i])});
    return worst;
}

TEST(Fire, ReachesTheEquilibriumOfLongDampedCyclingUnderAPlatenLoad) {
    const double stress = 5e6;  // [Pa], t = 1 m
    Specimen fire, explicit_run;
    build(fire, 12, 14, 7);
    build(explicit_run, 12, 14, 7);
    const double force = stress * fire.width;
    const double y0 = platen_y(fire);

    FireSettings fs;
    fs.tolerance = 1e-11;
    const FireResult r = fire_relax(fire.world, fs, FirePlaten{fire.top, -force});
    std::printf("[ measured ] FIRE: %llu cycles, ratio %.3g, platen error %.3g\n",
                static_cast<unsigned long long>(r.cycles), r.ratio, r.platen_error);
    ASSERT_TRUE(r.converged);

    // The independent path: PFC local damping 0.7 with the servo platen of the creep protocol,
    // cycled until both the unbalanced-force ratio and the servo error are below 1e-11 (two decades
    // below FIRE's tolerance: World's ratio does not see unbalanced moments, which lag).
    World& w = explicit_run.world;
    ServoSettings servo{0.5, 1.0};
    std::uint64_t cycles = 0;
    for (; cycles < 2000000; ++cycles) {
        Wall& top = w.walls()[explicit_run.top];
        const double dt = w.timestep();
        const double k = [&] {
            double sum = 0.0;
            const auto& t = w.wall_table<LinearModel>();
            for (std::size_t c = 0; c < t.size(); ++c)
                if (t.pair[c].j == explicit_run.top && t.state[c].fn != 0.0) sum += LinearModel::translational_stiffness(t.state[c]);
            return sum;
        }();
        top.velocity = {0.0, -servo_velocity(stress, top.force.y / explicit_run.width, explicit_run.width, k, dt, servo)};
        w.step();
        if (cycles % 100 == 99 && w.unbalanced_force_ratio() < 1e-11 &&
            std::abs(w.walls()[explicit_run.top].force.y - force) < 1e-11 * force)
            break;
    }
    std::printf("[ measured ] damped explicit cycling: %llu cycles\n", static_cast<unsigned long long>(cycles));
    ASSERT_LT(cycles, 2000000u);

    // Same state: the platen and every grain, relative to the platen settlement. Both solves stop at
    // ratios <= 1e-11, so the solve error is negligible; what remains (measured 2e-6 for the platen,
    // 1.1e-5 for the worst grain) is the path memory of the incremental bond laws, second order in the
    // per-cycle displacement, along the damped run's dynamic path. Bound 5e-5.
    const double settlement = y0 - platen_y(explicit_run);
    ASSERT_GT(settlement, 0.0);
    std::printf("[ measured ] platen difference / settlement = %.3g\n",
                std::abs(platen_y(fire) - platen_y(explicit_run)) / settlement);
    EXPECT_NEAR(platen_y(fire), platen_y(explicit_run), 5e-5 * settlement);
    const double worst = worst_grain_difference(fire, explicit_run);
    std::printf("[ measured ] worst grain position difference / settlement = %.3g\n", worst / settlement);
    EXPECT_LT(worst, 5e-5 * settlement);
    // FIRE's state is an equilibrium of the World's own damped cycle: 2,000 cycles from it (platen
    // held by the servo) move no grain by more than 1e-6 of the settlement (rounding-level motion).
    const std::vector<double> x0 = fire.world.particles().x, yy0 = fire.world.particles().y;
    for (int c = 0; c < 2000; ++c) {
        Wall& top = fire.world.walls()[fire.top];
        const double dt = fire.world.timestep();
        double k = 0.0;
        const auto& t = fire.world.wall_table<LinearModel>();
        for (std::size_t q = 0; q < t.size(); ++q)
            if (t.pair[q].j == fire.top && t.state[q].fn != 0.0) k += LinearModel::translational_stiffness(t.state[q]);
        top.velocity = {0.0, -servo_velocity(stress, top.force.y / fire.width, fire.width, k, dt, servo)};
        fire.world.step();
    }
    double moved = 0.0;
    for (std::size_t i = 0; i < x0.size(); ++i)
        moved = std::max({moved, std::abs(fire.world.particles().x[i] - x0[i]), std::abs(fire.world.particles().y[i] - yy0[i])});
    std::printf("[ measured ] largest grain motion in 2000 damped cycles after FIRE / settlement = %.3g\n", moved / settlement);
    EXPECT_LT(moved, 1e-6 * settlement);
    // FIRE's point: far fewer cycles than local damping for the same tolerance (measured 3-4x here;
    // the gap grows with the specimen size, docs/theory/physical-time-creep.md §5).
    EXPECT_LT(2 * r.cycles, cycles);
}

TEST(Fire, PredictorCoarseCorrectionAndDensityScalingReachTheSameEquilibrium) {
    // The elastic (frictionless, bonded) lattice has one equilibrium under the platen force. The
    // accelerated solve of the creep steps (a predicted start, the coarse axial correction, fictitious
    // masses) must find the same one: the bonds are incremental, so a predictor whose move the
    // contacts did not see as an increment would leave them at other forces and the grains elsewhere.
    const double stress = 5e6;
    Specimen plain, fast;
    build(plain, 12, 14, 7);
    build(fast, 12, 14, 7);
    const double force = stress * plain.width;
    const double y0 = platen_y(plain);
    FireSettings fs;
    fs.tolerance = 1e-11;
    const FireResult a = fire_relax(plain.world, fs, FirePlaten{plain.top, -force});
    ASSERT_TRUE(a.converged);
    const double settlement = y0 - platen_y(plain);
    ASSERT_GT(settlement, 0.0);

    // A predictor of 10 % of the settlement as a uniform strain (10x a creep step's move, which is a
    // step's creep strain, <= 1 % of the elastic one); the axial stiffness of the coarse correction 30 %
    // off the secant one (it only sets the size of each correction, not the answer). A predicted move
    // is made in one cycle, so the incremental bond laws remember it at second order: measured, the
    // worst grain differs by 2.2e-5 of the settlement without a predictor, 2.3e-5 / 3.4e-5 / 9.8e-5
    // with one of 10 / 35 / 70 % of it.
    FireStart start;
    const auto& p = fast.world.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
        start.dx.push_back(0.0);
        start.dy.push_back(-0.1 * settlement * p.y[i] / y0);
        start.dtheta.push_back(0.0);
    }
    start.platen_dy = -0.1 * settlement;
    FirePlaten platen{fast.top, -force};
    platen.axial_stiffness = 1.3 * force / settlement;
    platen.base_wall = fast.bottom;
    platen.coarse_interval = 30;  // about two transit times of the 14 rows
    FireSettings fd = fs;
    fd.density_scaling = true;
    const std::vector<double> mass_before = fast.world.particles().inv_mass;
    const FireResult b = fire_relax(fast.world, fd, platen, &start);
    std::printf("[ measured ] plain FIRE %llu cycles; predictor + coarse correction + density scaling %llu cycles\n",
                static_cast<unsigned long long>(a.cycles), static_cast<unsigned long long>(b.cycles));
    ASSERT_TRUE(b.converged);
    EXPECT_EQ(fast.world.particles().inv_mass, mass_before);  // the real masses are back
    // Same state to the path-memory bound of the test above (5e-5 of the settlement).
    EXPECT_NEAR(platen_y(fast), platen_y(plain), 5e-5 * settlement);
    const double worst = worst_grain_difference(fast, plain);
    std::printf("[ measured ] worst grain position difference / settlement = %.3g\n", worst / settlement);
    EXPECT_LT(worst, 5e-5 * settlement);
    EXPECT_LT(b.cycles, a.cycles);  // what it is for (1,860 vs 2,660 here; 3-7x on creep specimens)
}

TEST(Fire, ACoarseCorrectionWhenTheGrainsSettleReachesTheSameEquilibriumSooner) {
    // A creep step's solve in miniature: a tall lattice (80 rows) in equilibrium under a platen force
    // takes 1 % more. Its slow axial mode keeps the platen's force error above the tolerance after the
    // grains have settled. Corrected at once then, rather than at the periodic correction only, the
    // solve must find the same (unique) equilibrium, in fewer cycles.
    constexpr int kRows = 80;
    const double stress = 5e6;
    Specimen loaded;
    build(loaded, 6, kRows, 11);
    const double force = stress * loaded.width;
    const double y0 = platen_y(loaded);
    FireSettings fs;
    fs.tolerance = 1e-6;  // the creep solver's default
    fs.density_scaling = true;
    FireSettings tight = fs;
    tight.tolerance = 1e-9;
    ASSERT_TRUE(fire_relax(loaded.world, tight, FirePlaten{loaded.top, -force}).converged);
    const double settlement = y0 - platen_y(loaded);
    ASSERT_GT(settlement, 0.0);
    Specimen periodic = loaded, settled = loaded;
    // The coarse correction's stiffness 20 % off the secant (the creep solver takes a load's secant,
    // not a creep step's tangent).
    FirePlaten platen{loaded.top, -1.01 * force};
    platen.axial_stiffness = 0.8 * force / settlement;
    platen.base_wall = loaded.bottom;
    platen.coarse_interval = 400;  // about two transit times of the 80 rows at the scaled masses
    platen.coarse_when_settled = false;
    const FireResult a = fire_relax(periodic.world, fs, platen);
    platen.coarse_when_settled = true;
    const FireResult b = fire_relax(settled.world, fs, platen);
    std::printf("[ measured ] coarse correction every 400 cycles: %llu cycles; also when the grains settle: %llu\n",
                static_cast<unsigned long long>(a.cycles), static_cast<unsigned long long>(b.cycles));
    ASSERT_TRUE(a.converged);
    ASSERT_TRUE(b.converged);
    // The same equilibrium to what the tolerance allows. The platen's force error (1e-6) moves it by
    // 1e-6 of the settlement; a residual of 1e-6 of a contact force on every grain moves the grains
    // through the softest (axial) mode by up to ~rows x 1e-6 of the settlement. Bound: twice that,
    // 60x below the step's own settlement (1e-2), so a state the correction left wrong would show.
    const double bound = 2.0 * kRows * fs.tolerance * settlement;
    EXPECT_NEAR(platen_y(settled), platen_y(periodic), bound);
    const double worst = worst_grain_difference(settled, periodic);
    std::printf("[ measured ] platen difference / settlement = %.3g; worst grain %.3g (bound %.3g)\n",
                std::abs(platen_y(settled) - platen_y(periodic)) / settlement, worst / settlement, bound / settlement);
    EXPECT_LT(worst, bound);
    EXPECT_LT(b.cycles, a.cycles);  // what it is for
}

TEST(Fire, IsBitIdenticalForOneAndTwoThreads) {
    // Large enough (2,400 grains, > 1 sum block and > kMinParallelItems contacts) that the parallel
    // loops really split; a fixed number of cycles so both runs do the same work.
    auto run = [](int threads) {
        Specimen s;
        build(s, 48, 50, 3);
        s.world.set_threads(threads);
        FireSettings fs;
        fs.tolerance = 0.0;  // never converges: exactly max_cycles
        fs.max_cycles = 600;
        const FireResult r = fire_relax(s.world, fs, FirePlaten{s.top, -5e6 * s.width});
        EXPECT_EQ(r.cycles, 600u);
        return std::make_pair(s.world.particles(), platen_y(s));
    };
    const auto [p1, y1] = run(1);
    const auto [p2, y2] = run(2);
    ASSERT_EQ(p1.size(), p2.size());
    EXPECT_GT(p1.size(), 2048u);
    EXPECT_EQ(std::memcmp(p1.x.data(), p2.x.data(), p1.size() * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(p1.y.data(), p2.y.data(), p1.size() * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(p1.theta.data(), p2.theta.data(), p1.size() * sizeof(double)), 0);
    EXPECT_EQ(y1, y2);
}

// A state that goes non-finite is reported by what was integrating it: the explicit loop names its
// timestep (the usual cause there), an equilibrium solve says that it diverged and that the explicit
// timestep does not apply to it (a physical-time run that blew up was once told to use timestep =
// "auto", which it already did). A NaN inverse mass stands in for the divergence.
TEST(Fire, ABlowUpInASolveIsReportedAsTheSolvesAndNamesTheGrain) {
    Specimen s;
    build(s, 6, 6, 5);
    const std::size_t victim = 17;
    const long long id = s.world.particles().id[victim];
    s.world.particles().inv_mass[victim] = std::numeric_limits<double>::quiet_NaN();
    try {
        fire_relax(s.world, FireSettings{}, FirePlaten{s.top, -5e6 * s.width});
        ADD_FAILURE() << "a NaN state must stop the solve";
    } catch (const BlowUpError& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.particle(), id);
        EXPECT_NE(what.find("equilibrium solve (FIRE) diverged"), std::string::npos) << what;
        EXPECT_NE(what.find("particle " + std::to_string(id) + " "), std::string::npos) << what;
        EXPECT_EQ(what.find("timestep = \"auto\""), std::string::npos) << what;
    }
    Specimen t;
    build(t, 6, 6, 5);
    t.world.particles().inv_mass[victim] = std::numeric_limits<double>::quiet_NaN();
    try {
        t.world.step();
        ADD_FAILURE() << "a NaN state must stop the explicit loop";
    } catch (const BlowUpError& e) {
        EXPECT_NE(std::string(e.what()).find("timestep = \"auto\""), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace creepdem
