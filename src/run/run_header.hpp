#pragma once
// What opens a checkpoint's state: enough to make the run again without any other file (the
// scenario's text and overrides, the run's options, the specimen). run_scenario.cpp writes it,
// resume.cpp reads it.

#include <cstdint>
#include <string>
#include <vector>

#include "core/archive.hpp"
#include "specimen/specimen.hpp"

namespace creepdem {

/// Checkpoints keep the specimen a run was made from (run/resume.hpp).
template <class Archive>
void serialize(Archive& a, Specimen& s) {
    raw_all(a, s.thickness, s.x_min, s.y_min, s.x_max, s.y_max);
    a(s.id, s.x, s.y, s.radius, s.density, s.group);
    std::vector<std::uint8_t> genesis;  // CBOR: every double exactly
    if constexpr (!Archive::is_loading::value) genesis = nlohmann::json::to_cbor(s.genesis);
    raw_vector(a, genesis);
    if constexpr (Archive::is_loading::value) s.genesis = nlohmann::json::from_cbor(genesis);
    bool branched = s.world_state != nullptr;
    a(branched);
    std::string state = branched ? *s.world_state : std::string();
    if (branched) a(state);
    if constexpr (Archive::is_loading::value) s.world_state = branched ? std::make_shared<const std::string>(std::move(state)) : nullptr;
}

struct RunHeader {
    std::string file;                    ///< the scenario file as it was given (for messages)
    std::string text;                    ///< its text
    std::vector<std::string> overrides;  ///< --set overrides, in order
    std::uint64_t max_steps = 0;         ///< --max-steps (0 = none)
    bool pictures = true;                ///< --no-pictures not given
    std::uint32_t vtk_frames = 0;        ///< --vtk-frames (0 = not given)
    Specimen specimen;

    template <class Archive>
    void serialize(Archive& a) {
        a(file, text, overrides);
        raw_all(a, max_steps, pictures, vtk_frames);
        a(specimen);
    }
};

}  // namespace creepdem
