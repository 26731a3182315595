#include "calibrate/calibration_ranks.hpp"

#include <chrono>
#include <cstdio>
#include <thread>

#include "core/error.hpp"
#include "core/mpi_launch.hpp"

#ifdef CREEPDEM_HAVE_MPI
#include <mpi.h>
#endif

namespace creepdem::calibrate {

namespace {
int rank_ = 0;
int ranks_ = 1;
}  // namespace

int calibration_rank() { return rank_; }
int calibration_ranks() { return ranks_; }

#ifndef CREEPDEM_HAVE_MPI

RankSession::RankSession() {
    if (started_by_mpirun())
        throw InputError("started by mpirun, but this creepdem was built without MPI (install libopenmpi-dev and rebuild); "
                         "run the calibration without mpirun");
}
RankSession::~RankSession() = default;
std::vector<std::string> gather_from_all_ranks(const std::string& mine) { return {mine}; }
void wait_for_all_ranks() {}

#else

namespace {

// Completes a non-blocking collective by polling with a pause: Open MPI's blocking calls spin, and a
// rank waiting for a long run would take a core from the ranks that run.
void complete(MPI_Request& request) {
    for (int done = 0;;) {
        MPI_Test(&request, &done, MPI_STATUS_IGNORE);
        if (done) return;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

}  // namespace

RankSession::RankSession() {
    if (!started_by_mpirun()) return;
    MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
    active_ = true;
    if (rank_ != 0 && !std::freopen("/dev/null", "w", stdout)) {
        // Without /dev/null the rank's lines duplicate rank 0's: harmless, so carry on.
    }
}

RankSession::~RankSession() {
    if (!active_) return;
    wait_for_all_ranks();  // the others sleep while rank 0 finishes its report (and verification run)
    MPI_Finalize();
    rank_ = 0;
    ranks_ = 1;
}

std::vector<std::string> gather_from_all_ranks(const std::string& mine) {
    if (ranks_ == 1) return {mine};
    int size = static_cast<int>(mine.size());
    std::vector<int> sizes(static_cast<std::size_t>(ranks_));
    MPI_Request request;
    MPI_Iallgather(&size, 1, MPI_INT, sizes.data(), 1, MPI_INT, MPI_COMM_WORLD, &request);
    complete(request);
    std::vector<int> offsets(sizes.size(), 0);
    for (std::size_t r = 1; r < sizes.size(); ++r) offsets[r] = offsets[r - 1] + sizes[r - 1];
    std::string all(static_cast<std::size_t>(offsets.back() + sizes.back()), '\0');
    MPI_Iallgatherv(mine.data(), size, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, MPI_COMM_WORLD,
                    &request);
    complete(request);
    std::vector<std::string> out;
    for (std::size_t r = 0; r < sizes.size(); ++r)
        out.push_back(all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(sizes[r])));
    return out;
}

void wait_for_all_ranks() {
    if (ranks_ == 1) return;
    MPI_Request request;
    MPI_Ibarrier(MPI_COMM_WORLD, &request);
    complete(request);
}

#endif

}  // namespace creepdem::calibrate
