#pragma once
// Whether this process is one of several ranks that mpirun started (Open MPI sets
// OMPI_COMM_WORLD_SIZE, other launchers PMI_SIZE). Read from the environment only, so a build without
// MPI can still tell the user that it was started by mpirun and cannot take part.

#include <cstdlib>

namespace creepdem {

inline bool started_by_mpirun() {
    const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
    if (!size) size = std::getenv("PMI_SIZE");
    return size && std::atoi(size) > 1;
}

}  // namespace creepdem
