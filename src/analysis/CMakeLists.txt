# Crack-pattern analysis of a run's crack log: clusters, principal directions, wing cracks at flaw
# tips, the summary fields and clusters.csv, and the composition of several runs (Figure 9).
# docs/crack-pattern.md.
target_sources(creepdem_analysis PRIVATE
  principal_axis.cpp
  crack_clusters.cpp
  wing_cracks.cpp
  crack_pattern.cpp
  run_crack_pattern.cpp
  compose_runs.cpp
  creep_displacement.cpp
  crack_log_csv.cpp
  reanalyse_run.cpp
)
