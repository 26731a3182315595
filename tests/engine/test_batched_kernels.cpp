// The batched (four-contact, AVX2) force loop against the scalar one (engine/ball_force_loop.hpp,
// docs/dev/batched-kernels.md): on the same grains and contact states both must leave every force slot
// and every state field with the same bits, over contacts that are bonded or not, open or touching,
// slipping, breaking in tension or in shear, under each shear-strength law, with bond failure on or
// off, in explicit cycling and in a creep step's return mapping. The independent computation is the scalar kernel, itself tested against closed forms
// (test_parallel_bond.cpp).
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "engine/ball_force_loop.hpp"
#include "engine/models/linear_batch.hpp"
#include "engine/models/parallel_bond_batch.hpp"
#include "table7_bond.hpp"

namespace creepdem {
namespace {

using PB = ParallelBondModel;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Contacts {
    std::vector<double> x, y, vx, vy, omega, radius;
    std::vector<ContactPair> pairs;
    std::vector<PB::State> states;
    std::vector<PB::Cold> colds;
    std::vector<ForceSlot> slots;
    GrainArrays grains() const { return {x.data(), y.data(), vx.data(), vy.data(), omega.data(), radius.data()}; }
};

// `count` contacts, each between its own two grains: centre distances around R1 + R2 (some open),
// random velocities and spins, bond forces drawn up to about the strengths so that some break, linear
// shear forces up to about the Coulomb limit so that some slip, and a quarter of the contacts unbonded.
Contacts random_contacts(std::size_t count, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Contacts c;
    PB::Params p = test::table7_bond();
    p.linear.normal_damping_ratio = 0.2;  // a dashpot, so that its energy term is exercised
    p.tensile_strength_sd = 5e6;
    p.cohesion_sd = 2e6;
    for (std::size_t k = 0; k < count; ++k) {
        const double r1 = 0.2e-3 + 0.3e-3 * u(rng), r2 = 0.2e-3 + 0.3e-3 * u(rng);
        const double angle = 6.283185307179586 * u(rng);
        const double d = (r1 + r2) * (1.0 + 0.01 * (u(rng) - 0.7));  // 70 % touching
        const auto add = [&](double x, double y, double r) {
            c.x.push_back(x);
            c.y.push_back(y);
            c.radius.push_back(r);
            c.vx.push_back(0.05 * (u(rng) - 0.5));
            c.vy.push_back(0.05 * (u(rng) - 0.5));
            c.omega.push_back(50.0 * (u(rng) - 0.5));
        };
        const auto i = static_cast<std::uint32_t>(c.x.size());
        add(0.01 * u(rng), 0.01 * u(rng), r1);
        add(c.x.back() + d * std::cos(angle), c.y.back() + d * std::sin(angle), r2);
        c.pairs.push_back({i, i + 1});
        p.shear_strength_law = static_cast<ShearStrengthLaw>(rng() % 3);
        const ContactGeometry g{r1, r2, 1e-6, 1.0, false, d - r1 - r2};
        PB::State s = PB::create_bonded(p, g, i, i + 1);
        s.bonded = u(rng) > 0.25;
        if (s.bonded) {
            s.bond_fn = s.area * 35e6 * (u(rng) - 0.6);
            s.bond_fs = s.area * 14e6 * (u(rng) - 0.5);
            s.bond_moment = s.inertia / s.radius * 10e6 * (u(rng) - 0.5);
        }
        s.linear.fs = 2.0 * s.linear.mu * s.linear.kn * std::max(r1 + r2 - d, 0.0) * (u(rng) - 0.5);
        c.states.push_back(s);
    }
    c.colds.assign(count, PB::Cold{});
    c.slots.assign(count, ForceSlot{});
    return c;
}

void expect_same(const Contacts& a, const Contacts& b, const char* when) {
    for (std::size_t k = 0; k < a.states.size(); ++k) {
        const PB::State &s = a.states[k], &t = b.states[k];
        const double fields_a[] = {s.linear.fn, s.linear.fs, s.linear.dashpot_energy, s.bond_fn, s.bond_fs, s.bond_moment,
                                   a.colds[k].linear.slip_energy, a.colds[k].linear.dus_step, a.colds[k].failure.fracture_energy,
                                   a.slots[k].fx, a.slots[k].fy, a.slots[k].moment[0], a.slots[k].moment[1]};
        const double fields_b[] = {t.linear.fn, t.linear.fs, t.linear.dashpot_energy, t.bond_fn, t.bond_fs, t.bond_moment,
                                   b.colds[k].linear.slip_energy, b.colds[k].linear.dus_step, b.colds[k].failure.fracture_energy,
                                   b.slots[k].fx, b.slots[k].fy, b.slots[k].moment[0], b.slots[k].moment[1]};
        for (std::size_t f = 0; f < std::size(fields_a); ++f)
            ASSERT_TRUE(same_bits(fields_a[f], fields_b[f])) << when << ": contact " << k << ", field " << f << ": "
                                                             << fields_a[f] << " against " << fields_b[f];
        ASSERT_EQ(s.bonded, t.bonded) << when << ": contact " << k;
        ASSERT_EQ(s.pending_crack, t.pending_crack) << when << ": contact " << k;
    }
}

#if CREEPDEM_HAVE_AVX2_KERNELS
// The fours of `c` that BatchKernel<PB>::update takes itself at the contacts' present geometry and no
// increment (a count, to show that the test reaches both kernels).
CREEPDEM_AVX2 std::size_t fours_the_batched_kernel_takes(const Contacts& c, bool may_break) {
    std::size_t taken = 0;
    for (std::size_t k = 0; k + 4 <= c.states.size(); k += 4) {
        PB::State copy[4] = {c.states[k], c.states[k + 1], c.states[k + 2], c.states[k + 3]};
        PB::Cold cold[4] = {c.colds[k], c.colds[k + 1], c.colds[k + 2], c.colds[k + 3]};
        ContactKinematics4 kin{};
        for (int l = 0; l < 4; ++l) {
            const auto [i, j] = c.pairs[k + static_cast<std::size_t>(l)];
            const PairGeometry geo = pair_geometry(c.x[i], c.y[i], c.radius[i], c.x[j], c.y[j], c.radius[j]);
            kin.nx[l] = geo.nx;
            kin.ny[l] = geo.ny;
            kin.overlap[l] = geo.overlap;
        }
        kin.dt = 1e-7;
        kin.return_mapping = false;
        ContactForce4 f;
        taken += BatchKernel<PB>::update(copy, cold, kin, may_break, f) ? 1 : 0;
    }
    return taken;
}
#endif

TEST(BatchedKernels, TheParallelBondLoopLeavesTheScalarLoopsBits) {
#if !CREEPDEM_HAVE_AVX2_KERNELS
    GTEST_SKIP() << "no batched kernels on this architecture";
#else
    if (!cpu_has_avx2()) GTEST_SKIP() << "this processor has no AVX2";
    constexpr std::size_t kContacts = 4003;  // not a multiple of 4: the remainder runs contact by contact
    std::size_t batched_blocks = 0, scalar_blocks = 0, breaks = 0;
    // Seeds 1-6 cycle explicitly; 7-9 are a creep step's return mapping (TrialStep::ReturnMapping): the
    // linear part from the force committed when the step began (begin_creep_step), along its shear path.
    for (unsigned seed = 1; seed <= 9; ++seed) {
        const bool may_break = seed % 3 != 0;
        const TrialStep trial = seed > 6 ? TrialStep::ReturnMapping : TrialStep::None;
        Contacts scalar = random_contacts(kContacts, seed);
        if (trial == TrialStep::ReturnMapping) {
            std::mt19937_64 rng(seed);
            for (std::size_t k = 0; k < kContacts; ++k) {
                scalar.states[k].linear.fn = rng() % 2 ? 1.0 : 0.0;  // touching at the step's start, or not
                PB::begin_creep_step(scalar.states[k], scalar.colds[k], 1.0);
            }
        }
        Contacts batched = scalar;
        // Which fours the batched kernel takes itself (the rest go to the scalar kernel): both must occur.
        const std::size_t taken = fours_the_batched_kernel_takes(scalar, may_break);
        batched_blocks += taken;
        scalar_blocks += kContacts / 4 - taken;
        for (int step = 0; step < 40; ++step) {
            for (std::size_t k = 0; k < kContacts; ++k)
                ball_contact_force<PB>(static_cast<std::ptrdiff_t>(k), scalar.pairs.data(), scalar.states.data(),
                                       scalar.colds.data(), scalar.slots.data(), scalar.grains(), 1e-7, may_break,
                                       trial);
            batched_ball_force_loop<PB>(static_cast<std::ptrdiff_t>(kContacts), batched.pairs.data(), batched.states.data(),
                                        batched.colds.data(), batched.slots.data(), batched.grains(), 1e-7, may_break,
                                        trial, step % 2 + 1);
            expect_same(scalar, batched, trial == TrialStep::ReturnMapping ? "return mapping"
                                         : may_break                       ? "bond failure on"
                                                                           : "bond failure off");
            for (auto& s : scalar.states) breaks += s.pending_crack != 0;
            for (auto* c : {&scalar, &batched}) {
                for (auto& s : c->states) s.pending_crack = 0;  // as the World's crack log takes them
                for (std::size_t i = 0; i < c->x.size(); ++i) {  // the grains move on
                    c->x[i] += c->vx[i] * 1e-7;
                    c->y[i] += c->vy[i] * 1e-7;
                }
            }
        }
    }
    EXPECT_GT(batched_blocks, 500u) << "the batched kernel took too few fours to test it";
    EXPECT_GT(scalar_blocks, 500u) << "too few fours needed the scalar kernel";
    EXPECT_GT(breaks, 100u);
#endif
}

TEST(BatchedKernels, TheLinearLoopLeavesTheScalarLoopsBits) {
#if !CREEPDEM_HAVE_AVX2_KERNELS
    GTEST_SKIP() << "no batched kernels on this architecture";
#else
    if (!cpu_has_avx2()) GTEST_SKIP() << "this processor has no AVX2";
    // The linear parts of the contacts above as a linear model's table (unbonded contacts: a genesis,
    // the dense bench), explicitly and in a creep step's return mapping.
    constexpr std::size_t kContacts = 4001;
    std::size_t slipped = 0;
    for (const TrialStep trial : {TrialStep::None, TrialStep::ReturnMapping}) {
        const Contacts c = random_contacts(kContacts, trial == TrialStep::None ? 11 : 12);
        std::vector<LinearModel::State> scalar_states, batched_states;
        std::vector<LinearModel::Cold> scalar_colds(kContacts), batched_colds;
        for (std::size_t k = 0; k < kContacts; ++k) {
            scalar_states.push_back(c.states[k].linear);
            if (trial == TrialStep::ReturnMapping) {
                scalar_states[k].fn = k % 2 ? 1.0 : 0.0;  // touching at the step's start, or not
                LinearModel::begin_creep_step(scalar_states[k], scalar_colds[k], 1.0);
            }
        }
        batched_states = scalar_states;
        batched_colds = scalar_colds;
        std::vector<ForceSlot> scalar_slots(kContacts), batched_slots(kContacts);
        Contacts grains = c;
        for (int step = 0; step < 40; ++step) {
            for (std::size_t k = 0; k < kContacts; ++k)
                ball_contact_force<LinearModel>(static_cast<std::ptrdiff_t>(k), grains.pairs.data(), scalar_states.data(),
                                                scalar_colds.data(), scalar_slots.data(), grains.grains(), 1e-7, true, trial);
            batched_ball_force_loop<LinearModel>(static_cast<std::ptrdiff_t>(kContacts), grains.pairs.data(),
                                                 batched_states.data(), batched_colds.data(), batched_slots.data(),
                                                 grains.grains(), 1e-7, true, trial, step % 2 + 1);
            for (std::size_t k = 0; k < kContacts; ++k) {
                const LinearModel::State &a = scalar_states[k], &b = batched_states[k];
                const double fa[] = {a.fn, a.fs, a.dashpot_energy, scalar_colds[k].slip_energy, scalar_colds[k].dus_step,
                                     scalar_slots[k].fx, scalar_slots[k].fy, scalar_slots[k].moment[0], scalar_slots[k].moment[1]};
                const double fb[] = {b.fn, b.fs, b.dashpot_energy, batched_colds[k].slip_energy, batched_colds[k].dus_step,
                                     batched_slots[k].fx, batched_slots[k].fy, batched_slots[k].moment[0], batched_slots[k].moment[1]};
                for (std::size_t f = 0; f < std::size(fa); ++f)
                    ASSERT_TRUE(same_bits(fa[f], fb[f])) << "contact " << k << ", field " << f << ", step " << step;
            }
            for (std::size_t i = 0; i < grains.x.size(); ++i) {
                grains.x[i] += grains.vx[i] * 1e-7;
                grains.y[i] += grains.vy[i] * 1e-7;
            }
        }
        if (trial == TrialStep::None)
            for (const auto& cold : scalar_colds) slipped += cold.slip_energy > 0.0;
    }
    EXPECT_GT(slipped, 100u) << "too few contacts slipped to test the slip";
#endif
}

}  // namespace
}  // namespace creepdem
