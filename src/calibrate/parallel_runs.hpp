#pragma once
// Independent calibration runs side by side (a calibration sweep of independent runs uses both
// cores): run(i) for i = 0..n-1 on up to `jobs` std::threads, each thread taking the next index.
// Under mpirun (calibration_ranks.hpp) the runs are dealt out over the ranks instead, run i on rank
// i mod ranks (`jobs` is then ignored: one run at a time per rank, as a sweep runs its points), and
// every rank gets every result. Result i is stored at index i, so the outcome does not depend on
// which run finishes first, nor on the number of ranks. If runs throw, every run still finishes and
// the exception of the lowest index is rethrown (on every rank; an InputError or SimulationError keeps
// its kind across ranks).

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "calibrate/calibration_ranks.hpp"
#include "core/error.hpp"

namespace creepdem::calibrate {

namespace detail {

// One run's outcome as bytes for the other ranks: a kind byte (0 result, 1 InputError, 2
// SimulationError, 3 any other error), then the result's bytes or the error's message.
template <class Result>
std::string encode_outcome(const Result* result, const std::exception_ptr& error) {
    if (!error) return std::string(1, '\0') + std::string(reinterpret_cast<const char*>(result), sizeof(Result));
    try {
        std::rethrow_exception(error);
    } catch (const InputError& e) {
        return std::string(1, '\1') + e.what();
    } catch (const SimulationError& e) {
        return std::string(1, '\2') + e.what();
    } catch (const std::exception& e) {
        return std::string(1, '\3') + e.what();
    } catch (...) {
        return std::string(1, '\3') + "unknown error";
    }
}

template <class Result>
void decode_outcome(const std::string& bytes, Result& result, std::exception_ptr& error) {
    const std::string message = bytes.substr(1);
    switch (bytes.at(0)) {
        case '\0': std::memcpy(static_cast<void*>(&result), message.data(), sizeof(Result)); break;
        case '\1': error = std::make_exception_ptr(InputError(message)); break;
        case '\2': error = std::make_exception_ptr(SimulationError(message)); break;
        default: error = std::make_exception_ptr(std::runtime_error(message)); break;
    }
}

}  // namespace detail

template <class Result>
std::vector<Result> run_concurrently(std::size_t n, int jobs, const std::function<Result(std::size_t)>& run) {
    std::vector<Result> results(n);
    std::vector<std::exception_ptr> errors(n);
    const auto run_one = [&](std::size_t i) {
        try {
            results[i] = run(i);
        } catch (...) {
            errors[i] = std::current_exception();
        }
    };
    const auto ranks = static_cast<std::size_t>(calibration_ranks());
    if (ranks > 1) {
        static_assert(std::is_trivially_copyable_v<Result>, "results travel between ranks as bytes");
        const auto rank = static_cast<std::size_t>(calibration_rank());
        std::string mine;  // this rank's outcomes, in index order, each prefixed by its length
        for (std::size_t i = rank; i < n; i += ranks) {
            run_one(i);
            const std::string bytes = detail::encode_outcome(&results[i], errors[i]);
            const auto size = static_cast<std::uint32_t>(bytes.size());
            mine.append(reinterpret_cast<const char*>(&size), sizeof size).append(bytes);
        }
        const std::vector<std::string> all = gather_from_all_ranks(mine);
        for (std::size_t r = 0; r < ranks; ++r) {
            std::size_t at = 0;
            for (std::size_t i = r; i < n; i += ranks) {
                std::uint32_t size = 0;
                std::memcpy(&size, all[r].data() + at, sizeof size);
                detail::decode_outcome(all[r].substr(at + sizeof size, size), results[i], errors[i]);
                at += sizeof size + size;
            }
        }
    } else {
        std::atomic<std::size_t> next{0};
        const auto worker = [&] {
            for (std::size_t i = next++; i < n; i = next++) run_one(i);
        };
        const std::size_t threads = std::min<std::size_t>(n, static_cast<std::size_t>(std::max(jobs, 1)));
        if (threads <= 1) {
            worker();
        } else {
            std::vector<std::thread> pool;
            for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
            for (auto& t : pool) t.join();
        }
    }
    for (const auto& e : errors) {
        if (e) std::rethrow_exception(e);
    }
    return results;
}

}  // namespace creepdem::calibrate
