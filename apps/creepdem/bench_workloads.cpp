#include "bench_workloads.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "scenario/scenario.hpp"
#include "specimen/dense_packing.hpp"
#include "specimen/specimen.hpp"

namespace creepdem::cli {

BenchWorkload parse_bench_workload(const std::string& name) {
    if (name == "dense") return BenchWorkload::Dense;
    if (name == "bonded") return BenchWorkload::Bonded;
    if (name == "creep") return BenchWorkload::Creep;
    throw InputError(fmt::format("--workload: expected dense, bonded or creep, got '{}'", name));
}

const char* bench_workload_name(BenchWorkload w) {
    switch (w) {
        case BenchWorkload::Dense: return "dense";
        case BenchWorkload::Bonded: return "bonded";
        case BenchWorkload::Creep: return "creep";
    }
    return "?";
}

namespace {

// The contact models of examples/paper/ucs_intact.toml (paper Table 7); the creep workload adds the
// Burgers contacts of examples/paper/creep_multistage.toml.
constexpr const char* kScenario = R"(name = "bench_{workload}"
[simulation]
local_damping = 0.7
timestep = "auto"
seed = {seed}
threads = {threads}
[specimen]
file = "{file}"
[contacts]
bond_gap_tolerance = 2e-5                 # m: bonds across the gaps left by the overlap removal
{creep_group}
[contacts.ball_ball]
model = "linear"
effective_modulus = 1.45e9
stiffness_ratio = 1.5
friction = 0.5
[contacts.ball_wall]
model = "linear"
effective_modulus = 1.45e9
stiffness_ratio = 1.5
friction = 0.0
[contacts.bond]
model = "parallel_bond"
effective_modulus = 1.45e9
stiffness_ratio = 1.5
friction = 0.5
bond_effective_modulus = 1.45e9
bond_stiffness_ratio = 1.5
tensile_strength = 30e6
cohesion = 11e6
friction_angle_deg = 30.0
{creep_model}
[protocol]
kind = "uniaxial"
strain_rate = 0.5
)";

constexpr const char* kCreepGroup = R"(creep_group_radius = 0.485e-3
creep_contacts = "either")";

constexpr const char* kCreepModel = R"([contacts.creep]
model = "burgers"
kelvin_modulus = 0.1e9
kelvin_viscosity = 2.16e11
maxwell_modulus = 0.1e9
maxwell_viscosity = 2.16e12
friction = 0.5)";

// Genesis step 1 (specimen/genesis.hpp: compaction by radius expansion, as make_specimen does it) for
// `grains` grains of the paper's radii and porosity in a box of height 2 x width, then every radius
// reduced by half its largest overlap, so the specimen is stress-free and at rest (the peer benchmark's
// specimen is made the same way). Genesis steps 2-3 (isotropic stress, floaters) are left out: they
// change no cost per step, and their cycles grow with the specimen's size (hours at 1e6 grains).
Specimen make_bench_specimen(std::size_t grains, std::uint64_t seed, int threads) {
    DensePackingOptions o;
    o.count = grains;
    o.rmin = 0.2e-3;
    o.rmax = 0.5e-3;
    o.density = 2600.0;
    o.aspect_ratio = 0.5;
    o.target_porosity = 0.16;
    o.seed = seed;
    o.threads = threads;
    o.effective_modulus = 1.45e9;
    o.stiffness_ratio = 1.5;
    o.friction = 0.0;  // frictionless to the end, as genesis compacts
    DensePackingReport rep;
    World world = make_dense_assembly(o, &rep);
    std::vector<double> largest_overlap(world.particles().size(), 0.0);
    world.for_each_contact([&](const ContactView& c) {
        if (c.overlap <= 0.0) return;
        largest_overlap[c.i] = std::max(largest_overlap[c.i], c.overlap);
        if (!c.with_wall) largest_overlap[c.j] = std::max(largest_overlap[c.j], c.overlap);
    });
    ParticleStore& p = world.particles();
    for (std::size_t i = 0; i < p.size(); ++i) p.radius[i] -= 0.5 * largest_overlap[i];
    std::fill(p.vx.begin(), p.vx.end(), 0.0);
    std::fill(p.vy.begin(), p.vy.end(), 0.0);
    std::fill(p.omega.begin(), p.omega.end(), 0.0);
    Specimen s = specimen_from_world(world, 0.0, 0.0, rep.width, rep.height);
    s.genesis = {{"made_by", "creepdem bench: genesis step 1 (compaction), overlaps removed"},
                 {"porosity", rep.porosity},
                 {"seconds", rep.seconds},
                 {"cycles", rep.cycles}};
    return s;
}

// The cached specimen, or a new one saved to the cache.
Specimen bench_specimen(const std::filesystem::path& file, std::size_t grains, std::uint64_t seed, int threads) {
    if (std::filesystem::exists(file)) {
        try {
            return load_specimen(file);
        } catch (const InputError& e) {
            std::fprintf(stderr, "bench: %s; making the specimen again\n", e.what());
        }
    }
    std::fprintf(stderr, "bench: making a %zu-grain specimen (compaction, overlaps removed), saved to %s\n", grains, file.string().c_str());
    Specimen s = make_bench_specimen(grains, seed, threads);
    std::filesystem::create_directories(file.parent_path());
    save_specimen(s, file);
    return s;
}

}  // namespace

std::unique_ptr<RockWorld> make_bench_rock(BenchWorkload w, std::size_t grains, std::uint64_t seed, int threads,
                                           const std::filesystem::path& cache_dir) {
    if (w == BenchWorkload::Dense) throw InputError("make_bench_rock: the dense workload has no rock specimen");
    const std::filesystem::path file = cache_dir / fmt::format("compacted_{}_seed{}.csv", grains, seed);
    const bool creep = w == BenchWorkload::Creep;
    const std::string text =
        fmt::format(fmt::runtime(kScenario), fmt::arg("workload", bench_workload_name(w)), fmt::arg("seed", seed),
                    fmt::arg("threads", threads), fmt::arg("file", file.generic_string()), fmt::arg("creep_group", creep ? kCreepGroup : ""),
                    fmt::arg("creep_model", creep ? kCreepModel : ""));
    const Scenario sc = parse_scenario(text, "(bench scenario)");
    const Specimen sp = bench_specimen(file, grains, seed, threads);
    auto rock = std::make_unique<RockWorld>(make_rock_world(sc, sp));
    // The platens close at 0.5 /s, as the uniaxial test's strain ramp moves them (stages/strain_ramp.cpp).
    const double v = 0.5 * rock->h0 / 2.0;
    rock->world.walls()[rock->bottom].velocity = {0.0, v};
    rock->world.walls()[rock->top].velocity = {0.0, -v};
    return rock;
}

std::size_t resident_bytes() {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream s(line);
        std::string key;
        std::size_t kb = 0;
        s >> key >> kb;
        if (key == "VmRSS:") return kb * 1024;
    }
    return 0;
}

}  // namespace creepdem::cli
