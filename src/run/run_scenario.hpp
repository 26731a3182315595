#pragma once
// `creepdem run`: scenario -> world -> protocol -> outputs.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "scenario/scenario.hpp"
#include "specimen/specimen.hpp"

namespace creepdem {

struct RunOverrides {
    std::optional<std::filesystem::path> out_dir;   ///< replaces [output].dir
    std::optional<int> threads;                     ///< replaces [simulation].threads
    std::optional<std::uint64_t> max_steps;         ///< caps the run (quick looks, CLI tests)
    bool progress = true;
    bool pictures = true;
    std::optional<std::uint32_t> vtk_frames;         ///< replaces [output].vtk_frames (sweeps: their own default)
    std::optional<double> checkpoint_every;         ///< replaces [output].checkpoint_every [s]
    /// Input warnings (unit slips) are errors, and a run whose results are suspect exits 1.
    bool strict = false;
    /// Set by resume_run (run/resume.hpp): the checkpoint's test state and the specimen it was made from.
    std::shared_ptr<const std::string> resume;
    std::shared_ptr<const Specimen> specimen;
};

/// Builds the world described by the scenario (walls, particles, contact models).
World build_world(const Scenario& scenario);

/// Runs the scenario's protocol; returns the exit code (0 ok). Throws InputError before anything
/// runs if the scenario cannot be built; SimulationError (after writing what it has) if it fails.
int run_scenario(Scenario scenario, const RunOverrides& overrides);

}  // namespace creepdem
