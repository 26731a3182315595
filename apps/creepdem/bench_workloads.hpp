#pragma once
// The workloads of `creepdem bench` (bench/README.md):
//   dense  - a jammed linear assembly at rest inside four walls (specimen/dense_packing.hpp): the
//            engine's floor, with almost no contact searches;
//   bonded - the loop users run: a specimen of the paper's kind (genesis step 1, compaction: radii
//            0.2-0.5 mm, porosity 0.16, height = 2 x width, the requested grain count), parallel bonds installed
//            as in examples/paper/ucs_intact.toml, two platens closing at a strain rate of 0.5 /s, contact
//            detection live and bond failure checked every step;
//   creep  - the same with the Burger's Bonded Model of examples/paper/creep_multistage.toml (Burgers
//            contacts on the creep group's contacts), i.e. the explicit creep test's step.
// The bonded and creep specimens are made once per size and seed and kept in a cache folder.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "protocols/rock_setup.hpp"

namespace creepdem::cli {

enum class BenchWorkload { Dense, Bonded, Creep };

/// "dense", "bonded", "creep" (InputError naming --workload otherwise).
BenchWorkload parse_bench_workload(const std::string& name);
const char* bench_workload_name(BenchWorkload w);

/// A rock world of the bonded or creep workload with about `grains` grains, its platens moving.
/// The specimen is read from (or made and saved to) `cache_dir`.
std::unique_ptr<RockWorld> make_bench_rock(BenchWorkload w, std::size_t grains, std::uint64_t seed, int threads,
                                           const std::filesystem::path& cache_dir);

/// Resident memory of this process now [bytes] (/proc/self/status VmRSS; 0 if unknown).
std::size_t resident_bytes();

}  // namespace creepdem::cli
