#pragma once
// The checkpoint file (docs/checkpoints.md): a fixed header, then the run's state as opaque bytes.
//
//   16 bytes   magic "creepdem-ckpt\n\0\0"
//    4 bytes   format version (kCheckpointFormat)
//    8 bytes   layout fingerprint: the sizes of the raw structs in the state (one build's memory
//              layout; another build's file is refused rather than misread)
//    8 bytes   scenario hash: FNV-1a of the scenario text and its overrides (a checkpoint continues
//              only the run it came from)
//    8 bytes   state size, 8 bytes FNV-1a of the state
//    ...       the state
//
// Written atomically (core/atomic_file.hpp): a killed run leaves the previous complete checkpoint.
// Every defect is an InputError that says which one it is: missing, not a checkpoint, another format
// version, another build, truncated, corrupt, another scenario.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace creepdem {

inline constexpr std::uint32_t kCheckpointFormat = 5;  // 2: step control remembers failed solves; 3: the VTK frame schedule; 4: the grains' forces; 5: contact tables' cold columns

/// When and where a run saves itself.
struct CheckpointPolicy {
    std::filesystem::path file;      ///< DIR/checkpoint.bin
    double every_seconds = 600.0;    ///< wall-clock seconds between periodic checkpoints; 0 = at interrupts only
    std::uint64_t scenario_hash = 0;
    std::uint64_t layout = 0;
    /// Opens the state: what `creepdem resume` needs to make the run again (run/resume.hpp).
    std::string run_header;
    /// A completed run also writes DIR/final_state.bin: the run header and its final World
    /// (World::save_state), which other tests start from ([specimen] state).
    bool final_state = false;
};

struct CheckpointIdentity {
    std::uint64_t layout = 0;
    std::uint64_t scenario_hash = 0;
};

/// Writes header and state to `file` atomically.
void write_checkpoint_file(const std::filesystem::path& file, const CheckpointIdentity& id, std::string_view state);

struct CheckpointContents {
    std::uint64_t scenario_hash = 0;
    std::string state;
};

/// Reads a checkpoint written by a build of this `layout`. `expected_scenario`, when given, must
/// match the file's scenario hash.
CheckpointContents read_checkpoint_file(const std::filesystem::path& file, std::uint64_t layout,
                                        std::optional<std::uint64_t> expected_scenario = std::nullopt);

}  // namespace creepdem
