#pragma once
// Binary archives for checkpoints (cereal, Debian libcereal-dev): each type writes one serialize()
// that both saves and loads its fields, in a fixed order. What the helpers below add: trivially
// copyable values and arrays of them (particle arrays, contact states, stage results) as their bytes,
// one memcpy each. Raw bytes are only read back by the same build on the same platform; the
// checkpoint file's header carries a fingerprint of the layouts that checks it
// (record/checkpoint_file.hpp).

#include <cstdint>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <cereal/archives/binary.hpp>
#include <cereal/types/optional.hpp>
#include <cereal/types/string.hpp>
#include <cereal/types/utility.hpp>
#include <cereal/types/vector.hpp>

namespace creepdem {

using OutArchive = cereal::BinaryOutputArchive;
using InArchive = cereal::BinaryInputArchive;

template <class T>
concept RawBytes = std::is_trivially_copyable_v<T> && !std::is_pointer_v<T>;

/// A trivially copyable value as its bytes.
template <class Archive, RawBytes T>
void raw(Archive& a, T& value) {
    a(cereal::binary_data(&value, sizeof(T)));
}

/// A vector of trivially copyable values: its size, then its bytes.
template <class Archive, RawBytes T>
void raw_vector(Archive& a, std::vector<T>& v) {
    std::uint64_t n = v.size();
    a(n);
    if constexpr (Archive::is_loading::value) v.resize(n);
    if (n) a(cereal::binary_data(v.data(), n * sizeof(T)));
}

/// Several raw values in order.
template <class Archive, RawBytes... T>
void raw_all(Archive& a, T&... values) {
    (raw(a, values), ...);
}

/// `value` written to bytes with its serialize() (or raw, for a trivially copyable type).
template <class T>
std::string to_bytes(const T& value) {
    std::ostringstream out(std::ios::binary);
    {
        OutArchive a(out);
        if constexpr (RawBytes<T>) raw(a, const_cast<T&>(value));
        else a(const_cast<T&>(value));
    }
    return std::move(out).str();
}

/// The inverse of to_bytes; throws cereal::Exception when the bytes end early.
template <class T>
void from_bytes(const std::string& bytes, T& value) {
    std::istringstream in(bytes, std::ios::binary);
    InArchive a(in);
    if constexpr (RawBytes<T>) raw(a, value);
    else a(value);
}

}  // namespace creepdem
