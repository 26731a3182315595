# Laboratory creep data: reading, stages, fitting the analytic models, comparing with simulations
# (docs/calibration.md).
target_sources(creepdem_lab PRIVATE
  lab_curve.cpp
  load_stages.cpp
  superposition.cpp
  error_metrics.cpp
  creep_fit.cpp
  creep_life.cpp
  synthetic_lab.cpp
  curve_compare.cpp
  fit_report.cpp
  compare_report.cpp
)
