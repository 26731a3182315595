#pragma once
// Contacts of one model, stored flat and sorted by (i, j): one table per model in ModelList, so that a
// model's force loop runs over its own rows with one type and no branching. Ball-ball and ball-wall
// contacts of the same model live in two separate tables (the kinematics differ).

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/broad_phase.hpp"
#include "engine/models/cold_state.hpp"

namespace creepdem {

template <class Model>
struct ContactTable {
    using ModelType = Model;
    using State = typename Model::State;
    using Cold = ColdStateOf<Model>;
    std::vector<ContactPair> pair;  ///< (ball i, ball j > i) or (ball, wall index)
    std::vector<State> state;       ///< per-contact constants and history the force loop streams, named fields
    std::vector<Cold> cold;         ///< the fields read only on rare events (engine/models/cold_state.hpp)
    std::size_t size() const { return pair.size(); }
    void clear() {
        pair.clear();
        state.clear();
        cold.clear();
    }
    void reserve(std::size_t n) {
        pair.reserve(n);
        state.reserve(n);
        cold.reserve(n);
    }
    /// Drops every row from n on.
    void resize(std::size_t n) {
        pair.resize(n);
        state.resize(n);
        cold.resize(n);
    }
    void push_back(const ContactPair& p, const State& s, const Cold& c = Cold{}) {
        pair.push_back(p);
        state.push_back(s);
        cold.push_back(c);
    }
    /// Row `from` copied to row `to` (compaction, to <= from), every column.
    void copy_row(std::size_t from, std::size_t to) {
        pair[to] = pair[from];
        state[to] = state[from];
        cold[to] = cold[from];
    }
};

/// How many contacts ahead a force loop prefetches the contact state it will update (a parallel bond's
/// was four cache lines then, three now, and the hardware prefetcher alone left the loop waiting on them: -7 % per
/// step at 3, 6 or 12 ahead, bench/README.md). Any distance from 3 to 12 measured the same.
inline constexpr std::ptrdiff_t kStatePrefetchDistance = 8;

/// Asks for every cache line of base[index], to be written. A hint that never faults, also past the
/// end of a table; the address is formed as an integer, since a pointer past the end is undefined.
template <class T>
inline void prefetch_lines(const T* base, std::ptrdiff_t index) {
    const std::uintptr_t at = reinterpret_cast<std::uintptr_t>(base) + static_cast<std::uintptr_t>(index) * sizeof(T);
    for (std::size_t b = 0; b < sizeof(T); b += 64) __builtin_prefetch(reinterpret_cast<const void*>(at + b), 1);
}

/// Calls f(std::integral_constant<I>, table) for every table of a tuple of tables, in order (the fold the
/// World, FIRE and the solvers run over the model list).
template <class Tuple, class F>
void for_each_table(Tuple& tables, F&& f) {
    [&]<std::size_t... I>(std::index_sequence<I...>) {
        (f(std::integral_constant<std::size_t, I>{}, std::get<I>(tables)), ...);
    }(std::make_index_sequence<std::tuple_size_v<std::remove_const_t<Tuple>>>{});
}

/// Global-frame result of one contact this step: force on body 2 and moments on both bodies.
/// Written by exactly one contact, read by the per-particle gather (no atomics, any thread count).
struct ForceSlot {
    double fx, fy;     ///< force on body 2 [N]; body 1 gets the opposite
    double moment[2];  ///< moments on body 1 and body 2 [N m] (indexed by the gather's body bit)
};
static_assert(offsetof(ForceSlot, fx) == 0 && offsetof(ForceSlot, fy) == sizeof(double));

/// (fx, fy) in one register (a GCC/Clang vector extension, SSE2 on x86-64): the law of motion adds a
/// slot's force as a pair. Element-wise IEEE additions, so the bits of two scalar sums.
using ForcePair = double __attribute__((vector_size(16)));

/// A slot's force on body 2, (fx, fy), or on body 1, (-fx, -fy): the sign bits flipped, which is exact,
/// selected by the body bit without a branch.
inline ForcePair flip_unless_body2(const ForceSlot& s, std::uint32_t body2) {
    using Bits = std::uint64_t __attribute__((vector_size(16)));
    static constexpr Bits kFlip[2] = {{1ull << 63, 1ull << 63}, {0, 0}};
    Bits bits;
    std::memcpy(&bits, &s, sizeof bits);  // fx and fy, the slot's first 16 bytes
    bits ^= kFlip[body2];
    ForcePair f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

}  // namespace creepdem
