// A World saved and loaded (checkpoints, engine/world_state.inl) continues bit for bit: a run of 2N
// steps and a run of N steps, saved, loaded into a freshly set-up world and run N more steps, end in
// the same state, byte for byte, with bonds breaking, Burgers contacts creeping and a wall moving,
// across a contact search and at another thread count.
#include <cstring>
#include <sstream>

#include <gtest/gtest.h>

#include "assemblies.hpp"
#include "core/archive.hpp"
#include "engine/world.hpp"
#include "table7_bond.hpp"

namespace creepdem {
namespace {

// A bonded lattice, one contact in three Burgers, weak bonds, the top wall pressing down.
World make_world(int threads) {
    WorldSettings ws;
    ws.threads = threads;
    World world(ws);
    test::add_box(world, 0.02, 0.02);
    test::fill_lattice(world, 0.02, 0.02, 1.0e-3, 0.49e-3, 0.52e-3, 0.0, 7);
    ParallelBondModel::Params bond = test::table7_bond();
    bond.tensile_strength = 2e6;
    bond.cohesion = 1e6;
    BurgersModel::Params burgers;
    burgers.normal = {1e7, 1e3, 2e7, 1e4};
    burgers.shear = burgers.normal;
    burgers.friction = 0.5;
    world.set_default_models(bond.linear, bond.linear);
    world.set_contact_rule({bond.linear, burgers}, [](const ParticleStore&, std::uint32_t i, std::uint32_t j) {
        return (i + j) % 3 == 0 ? std::size_t{1} : std::size_t{0};
    });
    world.timestep();
    world.install_bonds(bond, 1e-4, [](const ParticleStore&, std::uint32_t i, std::uint32_t j) { return (i + j) % 3 != 0; });
    world.walls()[2].velocity = {0.0, -0.5};
    return world;
}

std::string bytes_of(const World& w) {
    std::ostringstream out(std::ios::binary);
    {
        OutArchive a(out);
        w.save_state(a);
    }
    return std::move(out).str();
}

TEST(WorldState, SavedAndLoadedWorldContinuesBitForBit) {
    constexpr std::uint64_t n = 1500;
    World straight = make_world(1);
    straight.run(2 * n);

    World first_half = make_world(1);
    first_half.run(n);
    const std::string saved = bytes_of(first_half);
    World resumed = make_world(2);
    {
        std::istringstream in(saved, std::ios::binary);
        InArchive a(in);
        resumed.load_state(a);
    }
    resumed.run(n);

    ASSERT_GT(straight.crack_counts().total(), 0u) << "the test needs bonds that break";
    ASSERT_GT(straight.search_count(), first_half.search_count()) << "the test needs a contact search after the save";
    EXPECT_EQ(resumed.cracks(), straight.cracks());
    EXPECT_EQ(resumed.step_count(), straight.step_count());
    const auto& a = straight.particles();
    const auto& b = resumed.particles();
    ASSERT_EQ(a.size(), b.size());
    for (auto field : {&ParticleStore::x, &ParticleStore::y, &ParticleStore::vx, &ParticleStore::vy, &ParticleStore::omega}) {
        EXPECT_EQ(0, std::memcmp((a.*field).data(), (b.*field).data(), a.size() * sizeof(double)));
    }
    // Every contact's force and every energy term: the contact states and the bookkeeping came back.
    std::vector<ContactView> ca, cb;
    straight.for_each_contact([&](const ContactView& c) { ca.push_back(c); });
    resumed.for_each_contact([&](const ContactView& c) { cb.push_back(c); });
    ASSERT_EQ(ca.size(), cb.size());
    for (std::size_t k = 0; k < ca.size(); ++k) {
        EXPECT_EQ(ca[k].fn, cb[k].fn);
        EXPECT_EQ(ca[k].fs, cb[k].fs);
        EXPECT_EQ(ca[k].model, cb[k].model);
    }
    const EnergyBalance ea = straight.energy(), eb = resumed.energy();
    EXPECT_EQ(ea.strain, eb.strain);
    EXPECT_EQ(ea.friction, eb.friction);
    EXPECT_EQ(ea.viscous, eb.viscous);
    EXPECT_EQ(ea.local_damping, eb.local_damping);
    EXPECT_EQ(ea.fracture, eb.fracture);
    EXPECT_EQ(ea.boundary_work, eb.boundary_work);
    EXPECT_EQ(straight.walls()[2].force.y, resumed.walls()[2].force.y);
}

TEST(WorldState, TruncatedStateIsRefused) {
    World w = make_world(1);
    w.run(10);
    std::string saved = bytes_of(w);
    saved.resize(saved.size() / 2);
    World other = make_world(1);
    std::istringstream in(saved, std::ios::binary);
    InArchive a(in);
    EXPECT_THROW(other.load_state(a), cereal::Exception);
}

}  // namespace
}  // namespace creepdem
