// The same run with 1 and 2 threads must give bit-identical states (forces are gathered per particle
// in a fixed order; sums use fixed blocks).
#include <cstring>

#include <gtest/gtest.h>

#include "assemblies.hpp"

namespace creepdem {
namespace {

// `switch_every` > 0: the thread count cycles through 1, 2, 3 every that many steps (what the thread
// governor of threads = 0 may do at any step, docs/dev/threads.md).
ParticleStore deposit(int threads, int switch_every = 0) {
    WorldSettings ws;
    ws.gravity = {0.0, -9.81};
    ws.threads = threads;
    World world(ws);
    LinearModel::Params lp;
    lp.effective_modulus = 1e8;
    lp.friction = 0.5;
    world.set_default_models(lp, lp);
    test::add_box(world, 0.03, 0.06);
    test::fill_lattice(world, 0.03, 0.05, 1.2e-3, 0.3e-3, 0.55e-3, 0.2, 5);
    if (switch_every > 0) {
        for (int k = 0; k < 20000; ++k) {
            if (k % switch_every == 0) world.set_threads(1 + (k / switch_every) % 3);
            world.step();
        }
    } else {
        world.run(20000);
    }
    EXPECT_GT(world.search_count(), 3u);  // contacts were rebuilt along the way
    return world.particles();
}

bool bit_equal(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(Determinism, OneAndTwoThreadsGiveBitIdenticalStates) {
    const auto a = deposit(1);
    const auto b = deposit(2);
    EXPECT_TRUE(bit_equal(a.x, b.x));
    EXPECT_TRUE(bit_equal(a.y, b.y));
    EXPECT_TRUE(bit_equal(a.vx, b.vx));
    EXPECT_TRUE(bit_equal(a.vy, b.vy));
    EXPECT_TRUE(bit_equal(a.omega, b.omega));
}

TEST(Determinism, ChangingTheThreadCountBetweenStepsChangesNoBit) {
    const auto a = deposit(1);
    const auto b = deposit(1, 37);
    EXPECT_TRUE(bit_equal(a.x, b.x));
    EXPECT_TRUE(bit_equal(a.y, b.y));
    EXPECT_TRUE(bit_equal(a.vx, b.vx));
    EXPECT_TRUE(bit_equal(a.vy, b.vy));
    EXPECT_TRUE(bit_equal(a.omega, b.omega));
}

}  // namespace
}  // namespace creepdem
