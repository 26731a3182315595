// `creepdem bench`: times World::step() on one of the workloads of bench_workloads.hpp (dense
// jammed assembly, bonded specimen under loading platens, the same with Burgers creep contacts) for a
// list of sizes and thread counts, prints a table and optionally writes a CSV.
//
// Each world is built once per size; each thread count then runs on the same World
// (World::set_threads; results do not depend on it), so later rows run on a slightly more loaded
// specimen. A measurement is a warm-up followed by timed steps; "contact updates" counts every
// contact in the tables (touching or within the search skin), since each is evaluated every step.
// The resident memory is the process's VmRSS after the measurement, divided by the grain count.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "bench_workloads.hpp"
#include "specimen/dense_packing.hpp"

namespace creepdem::cli {

namespace {

struct BenchOptions {
    std::string workload = "dense";
    std::filesystem::path cache = "out/bench/specimens";
    std::vector<std::size_t> sizes{10000, 100000};
    std::vector<int> threads{1, 2};
    std::uint64_t steps = 0;  // 0 = automatic
    double seconds = 3.0;
    std::uint64_t seed = 1;
    std::string kernels = "batched";  // or "scalar" (World::set_batched_kernels)
    std::filesystem::path out;
};

struct BenchRow {
    std::size_t particles = 0, contacts = 0;
    int threads = 0;
    std::uint64_t steps = 0, searches = 0, cracks = 0;
    double seconds = 0.0, build_seconds = 0.0;
    std::size_t resident_bytes = 0;
    double ns_per_particle_step() const { return 1e9 / particle_steps_per_s(); }
    double resident_bytes_per_grain() const { return static_cast<double>(resident_bytes) / static_cast<double>(particles); }
    double particle_steps_per_s() const { return static_cast<double>(particles * steps) / seconds; }
    double contact_updates_per_s() const { return static_cast<double>(contacts * steps) / seconds; }
};

double time_steps(World& world, std::uint64_t steps) {
    const auto t0 = std::chrono::steady_clock::now();
    world.run(steps);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Warm-up (also the calibration of the automatic step count), then the timed steps.
BenchRow measure(World& world, std::size_t grains, int threads, const BenchOptions& o) {
    world.set_threads(threads);
    BenchRow row;
    row.particles = grains;
    row.threads = threads;
    const std::uint64_t warm = std::max<std::uint64_t>(5, 2'000'000 / grains);
    const double warm_s = time_steps(world, warm);
    row.steps = o.steps > 0 ? o.steps
                            : std::max<std::uint64_t>(10, static_cast<std::uint64_t>(o.seconds * static_cast<double>(warm) / warm_s));
    row.contacts = world.contact_count();
    const std::uint64_t searches0 = world.search_count();
    const std::uint64_t cracks0 = world.crack_counts().total();
    row.seconds = time_steps(world, row.steps);
    row.searches = world.search_count() - searches0;
    row.cracks = world.crack_counts().total() - cracks0;
    row.resident_bytes = resident_bytes();
    return row;
}

int run_bench(const BenchOptions& o) {
    const BenchWorkload workload = parse_bench_workload(o.workload);
    for (std::size_t n : o.sizes)
        if (n < 10) throw InputError(fmt::format("--sizes: each size must be >= 10 disks, got {}", n));
    for (int t : o.threads)
        if (t < 0) throw InputError(fmt::format("--threads: each thread count must be >= 0 (0 = auto), got {}", t));
    if (!(o.seconds > 0.0)) throw InputError("--seconds must be > 0");
    const char* policy = std::getenv("OMP_WAIT_POLICY");
    const bool batched = o.kernels == "batched" && cpu_has_avx2();
    std::printf("creepdem bench --workload %s: OMP_WAIT_POLICY=%s, contact kernels %s\n", bench_workload_name(workload),
                policy ? policy : "(unset: OpenMP default)",
                batched ? "batched (4 contacts at a time, AVX2)" : cpu_has_avx2() ? "scalar" : "scalar (no AVX2 here)");
    int max_threads = *std::max_element(o.threads.begin(), o.threads.end());
    if (std::find(o.threads.begin(), o.threads.end(), 0) != o.threads.end()) max_threads = 0;  // auto: all cores

    std::vector<BenchRow> rows;
    for (std::size_t n : o.sizes) {
        std::unique_ptr<World> dense;
        std::unique_ptr<RockWorld> rock;
        double build_seconds = 0.0;
        if (workload == BenchWorkload::Dense) {
            DensePackingOptions po;
            po.count = n;
            po.seed = o.seed;
            po.rmin = 0.2e-3;  // the standard assembly of bench/README.md: radius uniform in 0.2-0.5 mm
            po.rmax = 0.5e-3;
            po.threads = max_threads;
            DensePackingReport rep;
            dense = std::make_unique<World>(make_dense_assembly(po, &rep));
            build_seconds = rep.seconds;
            std::printf("  built %zu disks in %.2f s (placement %.2f s, %llu cycles, %llu searches): porosity %.4f, "
                        "ratio %.2e, coordination %.2f, floaters %zu, max overlap %.2f%% R\n",
                        n, rep.seconds, rep.placement_seconds, static_cast<unsigned long long>(rep.cycles),
                        static_cast<unsigned long long>(rep.searches), rep.porosity, rep.unbalanced_ratio,
                        rep.mean_coordination, rep.floaters, 100.0 * rep.max_overlap_ratio);
        } else {
            const auto t0 = std::chrono::steady_clock::now();
            rock = make_bench_rock(workload, n, o.seed, max_threads, o.cache);
            build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            std::printf("  %zu grains (%zu asked), %zu bonds, %zu creep contacts, set up in %.2f s\n",
                        rock->world.particles().size(), n, rock->bonds, rock->creep_contacts, build_seconds);
        }
        std::fflush(stdout);
        World& world = dense ? *dense : rock->world;
        world.set_batched_kernels(batched);
        for (int t : o.threads) {
            BenchRow row = measure(world, world.particles().size(), t, o);
            row.build_seconds = build_seconds;
            rows.push_back(row);
        }
    }

    auto threads_text = [](int t) { return t > 0 ? std::to_string(t) : std::string("auto"); };
    std::printf("\n%10s %10s %7s %8s %9s %14s %14s %8s %11s %7s %8s %8s\n", "particles", "contacts", "threads", "steps",
                "seconds", "particle-st/s", "contact-upd/s", "ns/p-st", "search/1000", "cracks", "B/grain", "build_s");
    for (const BenchRow& r : rows) {
        std::printf("%10zu %10zu %7s %8llu %9.3f %14.4g %14.4g %8.1f %11.2f %7llu %8.0f %8.2f\n", r.particles, r.contacts,
                    threads_text(r.threads).c_str(), static_cast<unsigned long long>(r.steps), r.seconds, r.particle_steps_per_s(),
                    r.contact_updates_per_s(), r.ns_per_particle_step(),
                    1000.0 * static_cast<double>(r.searches) / static_cast<double>(r.steps),
                    static_cast<unsigned long long>(r.cracks), r.resident_bytes_per_grain(), r.build_seconds);
    }
    if (!o.out.empty()) {
        std::string csv = "workload,particles,contacts,threads,steps,seconds,particle_steps_per_s,contact_updates_per_s,"
                          "ns_per_particle_step,searches,cracks,resident_bytes_per_grain,build_seconds,kernels\n";
        for (const BenchRow& r : rows) {
            csv += fmt::format("{},{},{},{},{},{:.6g},{:.6g},{:.6g},{:.4g},{},{},{:.0f},{:.6g},{}\n", bench_workload_name(workload),
                               r.particles, r.contacts, threads_text(r.threads), r.steps, r.seconds, r.particle_steps_per_s(),
                               r.contact_updates_per_s(), r.ns_per_particle_step(), r.searches, r.cracks,
                               r.resident_bytes_per_grain(), r.build_seconds, batched ? "batched" : "scalar");
        }
        write_file_atomically(o.out, csv);
        std::printf("-> %s\n", o.out.string().c_str());
    }
    return kExitOk;
}

}  // namespace

void register_bench(CLI::App& app, Action& action) {
    auto options = std::make_shared<BenchOptions>();
    CLI::App* cmd = app.add_subcommand(
        "bench",
        "Time World::step() per size and thread count (bench/README.md). Workloads: dense = a jammed linear assembly "
        "at rest in four walls; bonded = a compacted specimen of the paper's kind (overlaps removed), parallel bonds installed, two platens "
        "loading at 0.5 /s, detection live, bonds breakable; creep = the same with the Burgers contacts of the paper's "
        "creep test. Prints particle-steps/s, contact-updates/s, ns per particle-step and resident bytes per grain.");
    cmd->add_option("--workload", options->workload, "dense, bonded or creep")->capture_default_str();
    cmd->add_option("--cache", options->cache,
                    "folder of the bonded and creep workloads' specimens (made on first use, then reused)")
        ->capture_default_str();
    cmd->add_option("--sizes", options->sizes, "comma-separated numbers of disks (default 10000,100000)")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--threads", options->threads, "comma-separated OpenMP thread counts, 0 = auto (the count chosen by measurement, as runs do by default)")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--steps", options->steps,
                    "timed steps per measurement (default 0 = automatic, about --seconds of wall-clock time each)")
        ->capture_default_str();
    cmd->add_option("--seconds", options->seconds, "target duration of one measurement when --steps is 0 [s]")
        ->capture_default_str();
    cmd->add_option("--seed", options->seed, "random seed of the assemblies")->capture_default_str();
    cmd->add_option("--kernels", options->kernels,
                    "contact kernels: batched (four contacts at a time where a model has such a kernel and the processor "
                    "AVX2, as runs do) or scalar (contact by contact); the results are the same bits")
        ->check(CLI::IsMember({"batched", "scalar"}))
        ->capture_default_str();
    cmd->add_option("--out", options->out,
                    "optional CSV file, one row per measurement (columns in bench/README.md; written atomically)");
    cmd->callback([options, &action] { action = [options] { return run_bench(*options); }; });
}

}  // namespace creepdem::cli
