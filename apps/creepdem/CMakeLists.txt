target_sources(creepdem PRIVATE
  main.cpp
  cmd_analytic.cpp
  cmd_run.cpp
  cmd_sweep.cpp
  cmd_creep_life.cpp
  cmd_bench.cpp
  bench_workloads.cpp
  cmd_fit.cpp
  cmd_compare.cpp
  cmd_synthetic_lab.cpp
  cmd_calibrate.cpp
  cmd_compose.cpp
  cmd_crack_pattern.cpp
)
