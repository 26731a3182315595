# Parameter sweeps: a sweep file's points, each a creepdem run in its own folder, locally or over MPI
# ranks (docs/sweeps.md).
target_sources(creepdem_sweep PRIVATE
  sweep_definition.cpp
  sweep_runner.cpp
  sweep_mpi.cpp
)
