#pragma once
// A test series shares one specimen (as in the paper): the first run that needs it makes it by genesis
// and saves it; later runs load it, as long as the saved file was made with the same genesis settings.

#include <filesystem>
#include <optional>

#include "specimen/genesis.hpp"
#include "specimen/specimen.hpp"

namespace creepdem {

/// A bonded-rock specimen: loaded from `file`, or made by genesis (and saved to `file` for reuse).
struct SpecimenDef {
    std::filesystem::path file;          ///< particles CSV of the specimen (see specimen/specimen.hpp)
    std::optional<GenesisDef> genesis;   ///< how to make it when the file does not exist (or is stale)
    /// Or: the final state of another test (DIR/final_state.bin), whose grains, contacts and walls this
    /// test starts from (run/branch.hpp).
    std::optional<std::filesystem::path> state;
};

/// Loads def.file if it exists and matches def.genesis (or no genesis is given); otherwise runs genesis
/// and saves the result to def.file. Prints what it did to stderr unless quiet.
Specimen obtain_specimen(const SpecimenDef& def, int threads, bool verbose);

}  // namespace creepdem
