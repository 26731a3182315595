#pragma once
// Sums that give the same bits for any thread count: the range is cut into fixed blocks (independent
// of the number of threads), blocks are summed in parallel, and the block sums are added in order.
// An OpenMP reduction(+) would add partial sums in a thread-count-dependent order.

#include <cstddef>
#include <vector>

namespace creepdem {

inline constexpr std::size_t kSumBlock = 2048;

/// Sum of term(k) for k < n. T is double or a small aggregate of sums with += (several sums in one
/// pass over the data); every member is added in the same fixed order.
template <class T = double, class F>
T deterministic_sum(std::size_t n, int threads, F&& term) {
    const std::size_t blocks = (n + kSumBlock - 1) / kSumBlock;
    std::vector<T> partial(blocks, T{});
#pragma omp parallel for num_threads(threads) schedule(static) if (blocks > 1)
    for (std::size_t b = 0; b < blocks; ++b) {
        T s{};
        const std::size_t end = (b + 1) * kSumBlock < n ? (b + 1) * kSumBlock : n;
        for (std::size_t k = b * kSumBlock; k < end; ++k) s += term(k);
        partial[b] = s;
    }
    T total{};
    for (const T& s : partial) total += s;
    return total;
}

}  // namespace creepdem
