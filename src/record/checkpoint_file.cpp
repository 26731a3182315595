#include "record/checkpoint_file.hpp"

#include <cstring>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/fnv1a.hpp"

namespace creepdem {

namespace {

constexpr char kMagic[16] = {'c', 'r', 'e', 'e', 'p', 'd', 'e', 'm', '-', 'c', 'k', 'p', 't', '\n', '\0', '\0'};
constexpr std::size_t kHeaderSize = 16 + 4 + 8 + 8 + 8 + 8;

struct Header {
    std::uint32_t format = 0;
    std::uint64_t layout = 0, scenario = 0, size = 0, checksum = 0;
};

template <class T>
void put(std::string& out, T value) {
    out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

template <class T>
T get(const std::string& in, std::size_t& at) {
    T value;
    std::memcpy(&value, in.data() + at, sizeof value);
    at += sizeof value;
    return value;
}

std::string read_all(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw InputError(fmt::format("{}: no checkpoint here (a run writes DIR/checkpoint.bin when it is interrupted "
                                     "and every [output] checkpoint_every seconds)", file.string()));
    }
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Header read_header(const std::string& bytes, const std::filesystem::path& file) {
    if (bytes.size() < kHeaderSize || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
        throw InputError(fmt::format("{}: not a creepdem checkpoint (it does not start with the checkpoint header)",
                                     file.string()));
    }
    std::size_t at = sizeof kMagic;
    Header h;
    h.format = get<std::uint32_t>(bytes, at);
    h.layout = get<std::uint64_t>(bytes, at);
    h.scenario = get<std::uint64_t>(bytes, at);
    h.size = get<std::uint64_t>(bytes, at);
    h.checksum = get<std::uint64_t>(bytes, at);
    if (h.format != kCheckpointFormat) {
        throw InputError(fmt::format("{}: checkpoint format version {}, this creepdem reads version {}; rerun the test",
                                     file.string(), h.format, kCheckpointFormat));
    }
    return h;
}

}  // namespace

void write_checkpoint_file(const std::filesystem::path& file, const CheckpointIdentity& id, std::string_view state) {
    std::string out;
    out.reserve(kHeaderSize + state.size());
    out.append(kMagic, sizeof kMagic);
    put(out, kCheckpointFormat);
    put(out, id.layout);
    put(out, id.scenario_hash);
    put(out, static_cast<std::uint64_t>(state.size()));
    put(out, fnv1a_64(state));
    out.append(state);
    write_file_atomically(file, out);
}

CheckpointContents read_checkpoint_file(const std::filesystem::path& file, std::uint64_t layout,
                                        std::optional<std::uint64_t> expected_scenario) {
    const std::string bytes = read_all(file);
    const Header h = read_header(bytes, file);
    if (h.layout != layout) {
        throw InputError(fmt::format("{}: written by another build of creepdem (its data layout {} is not this build's {}); "
                                     "resume it with the build that wrote it, or rerun the test",
                                     file.string(), hash_hex(h.layout), hash_hex(layout)));
    }
    const std::size_t held = bytes.size() - kHeaderSize;
    if (held != h.size) {
        throw InputError(fmt::format("{}: truncated: the header promises {} bytes of state, the file holds {}",
                                     file.string(), h.size, held));
    }
    std::string state = bytes.substr(kHeaderSize);
    if (fnv1a_64(state) != h.checksum) {
        throw InputError(fmt::format("{}: corrupt: the checksum of its state does not match its header", file.string()));
    }
    if (expected_scenario && *expected_scenario != h.scenario) {
        throw InputError(fmt::format("{}: written by another scenario (hash {}), not this one (hash {})", file.string(),
                                     hash_hex(h.scenario), hash_hex(*expected_scenario)));
    }
    return {h.scenario, std::move(state)};
}

}  // namespace creepdem
