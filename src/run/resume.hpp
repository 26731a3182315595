#pragma once
// Checkpoints of a run, the run's side (docs/checkpoints.md): what a checkpoint needs to make the run
// again -- the scenario's text and overrides, the run's options and the specimen itself, so that a
// resumed run depends on no file but its checkpoint -- and `creepdem resume DIR`.

#include <cstdint>
#include <filesystem>

#include "run/run_header.hpp"
#include "run/run_scenario.hpp"

namespace creepdem {

/// The checkpoint file of an output directory.
std::filesystem::path checkpoint_path(const std::filesystem::path& out_dir);

/// A fingerprint of the memory layouts a checkpoint holds as raw bytes (this build's).
std::uint64_t checkpoint_layout();

/// A checkpoint or final-state file read and split: the run's header and what follows it (the test's
/// state, or the final World). Throws InputError for every defect of the file (record/checkpoint_file.hpp).
struct RunFile {
    std::uint64_t scenario_hash = 0;
    RunHeader header;
    std::shared_ptr<std::string> rest;
};
RunFile read_run_file(const std::filesystem::path& file);

/// Continues the run whose checkpoint is in `out_dir` (its outputs go on there). `overrides` may change
/// the threads and the progress output, nothing that moves results. Returns the exit code; throws
/// InputError for a missing, truncated, corrupt or foreign checkpoint.
int resume_run(const std::filesystem::path& out_dir, const RunOverrides& overrides);

}  // namespace creepdem
