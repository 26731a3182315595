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

struct RunHeader {
    std::string file;                    ///< the scenario file as it was given (for messages)
    std::string text;                    ///< its text
    std::vector<std::string> overrides;  ///< --set overrides, in order
    std::uint64_t max_steps = 0;         ///< --max-steps (0 = none)
    bool pictures = true;                ///< --no-pictures not given
    Specimen specimen;

    template <class Archive>
    void serialize(Archive& a) {
        a(file, text, overrides);
        raw_all(a, max_steps, pictures);
        a(specimen);
    }
};

}  // namespace creepdem
