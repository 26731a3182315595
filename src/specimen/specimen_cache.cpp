#include "specimen/specimen_cache.hpp"

#include <cstdio>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "core/error.hpp"
#include "specimen/genesis.hpp"

namespace creepdem {

Specimen obtain_specimen(const SpecimenDef& def, int threads, bool verbose) {
    if (std::filesystem::exists(def.file)) {
        std::optional<Specimen> s;
        try {
            s = load_specimen(def.file);
        } catch (const SpecimenOutOfStep& e) {
            if (!def.genesis) throw;
            std::fprintf(stderr, "specimen: %s; making it again\n", e.what());
        }
        const bool matches = s && (!def.genesis || s->genesis.value("key", std::string{}) == genesis_key(*def.genesis));
        if (matches) {
            if (verbose) std::fprintf(stderr, "specimen: loaded %zu grains from %s\n", s->size(), def.file.string().c_str());
            return *s;
        }
        if (verbose && s) {
            std::fprintf(stderr, "specimen: %s was made with other genesis settings; making it again\n",
                         def.file.string().c_str());
        }
    } else if (!def.genesis) {
        throw KeyedInputError("specimen.file", fmt::format("'{}' does not exist, and there is no [specimen.genesis] "
                                                           "to make it", def.file.string()));
    }
    if (verbose) std::fprintf(stderr, "specimen: genesis of %s ...\n", def.file.string().c_str());
    Specimen s = make_specimen(*def.genesis, threads);
    save_specimen(s, def.file);
    if (verbose) {
        std::fprintf(stderr, "specimen: %zu grains, porosity %.4f, made in %.1f s, saved to %s\n", s.size(),
                     s.genesis.value("porosity", 0.0), s.genesis.value("seconds", 0.0), def.file.string().c_str());
    }
    return s;
}

}  // namespace creepdem
