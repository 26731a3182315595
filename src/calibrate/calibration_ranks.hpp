#pragma once
// A calibration over the ranks of an mpirun job (docs/sweeps.md "Calibrations over MPI"). Every rank
// runs the same calibration program: the runs of each batch are dealt out by index (run i on rank
// i mod ranks, parallel_runs.hpp), and every rank receives every result, so all ranks take the same
// next step, bit for bit, and only rank 0 prints and writes the calibration's own files. A rank that
// waits for the others sleeps between polls, so it takes no core from the ranks that run.

#include <string>
#include <vector>

namespace creepdem::calibrate {

/// MPI for the lifetime of a calibration command when mpirun started this process (MPI_Init ..
/// MPI_Finalize), nothing otherwise. Ranks other than 0 print nothing on stdout. Throws InputError
/// under mpirun in a build without MPI.
class RankSession {
public:
    RankSession();
    ~RankSession();
    RankSession(const RankSession&) = delete;
    RankSession& operator=(const RankSession&) = delete;

private:
    bool active_ = false;
};

/// This process's rank and the number of ranks (0 and 1 outside a RankSession under mpirun).
int calibration_rank();
int calibration_ranks();
/// Every rank's `mine`, by rank; every rank gets the same list. Collective: all ranks call it.
std::vector<std::string> gather_from_all_ranks(const std::string& mine);
/// Returns when every rank has called it. Collective.
void wait_for_all_ranks();

}  // namespace creepdem::calibrate
